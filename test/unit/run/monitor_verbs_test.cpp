// The pure parts of swarm-monitor's ROS 2 verbs: echo --field picks one field of a sample, and hz
// and bw give the rate, the spread of the period and the sizes of a topic's samples.
#include "run/monitor/field.hpp"
#include "run/monitor/rates.hpp"

#include <gtest/gtest.h>

namespace {

using namespace swarm::monitor;

TEST(Field, PicksANestedFieldOrAnArraysElementAsJson)
{
    const std::string sample =
        R"({"tick":7,"robots":[{"id":0,"pose":{"x":0.5,"y":-1}},{"id":1,"behaviour":"at_fire"}],"fire":{"burning":true}})";
    EXPECT_EQ(select_field(sample, "tick"), "7");
    EXPECT_EQ(select_field(sample, "robots.0.pose.x"), "0.5");
    EXPECT_EQ(select_field(sample, "robots.1.behaviour"), "\"at_fire\"");
    EXPECT_EQ(select_field(sample, "fire"), R"({"burning":true})");
    EXPECT_EQ(select_field(sample, "robots.1"), R"({"id":1,"behaviour":"at_fire"})");
    for (const char* missing : {"pose", "robots.2", "robots.x", "robots.-1", "tick.value", "fire.burning.x"})
        EXPECT_EQ(select_field(sample, missing), std::nullopt) << missing;
}

TEST(Rates, GivesTheRateAndThePeriodsMinMaxAndStdDevAsRos2TopicHz)
{
    TopicRates r;
    // Periods 0.1, 0.1, 0.2, 0.2 s: mean 0.15, population std dev 0.05.
    for (double at : {1.0, 1.1, 1.2, 1.4, 1.6})
        r.add(at, 100);
    const auto w = r.window(1.0);
    EXPECT_EQ(w.samples, 5u);
    EXPECT_DOUBLE_EQ(w.rate_hz, 5.0);
    EXPECT_NEAR(*w.min_period_s, 0.1, 1e-12);
    EXPECT_NEAR(*w.max_period_s, 0.2, 1e-12);
    EXPECT_NEAR(*w.std_dev_period_s, 0.05, 1e-12);
    // The next window's first period counts from the last sample of this one.
    r.add(2.6, 300);
    const auto next = r.window(2.0);
    EXPECT_EQ(next.samples, 1u);
    EXPECT_NEAR(*next.min_period_s, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(next.rate_hz, 0.5);
    const auto total = r.total(4.0);
    EXPECT_EQ(total.samples, 6u);
    EXPECT_NEAR(*total.max_period_s, 1.0, 1e-12);
}

TEST(Rates, GivesBytesPerSecondAndTheSizesAsRos2TopicBw)
{
    TopicRates r;
    r.add(0.0, 100);
    r.add(0.5, 300);
    const auto w = r.window(2.0);
    EXPECT_EQ(w.bytes, 400u);
    EXPECT_DOUBLE_EQ(w.bytes_per_s, 200.0);
    EXPECT_EQ(w.min_bytes, 100u);
    EXPECT_EQ(w.max_bytes, 300u);
    EXPECT_DOUBLE_EQ(w.mean_bytes, 200.0);
    const auto empty = r.window(1.0);
    EXPECT_EQ(empty.samples, 0u);
    EXPECT_FALSE(empty.min_period_s.has_value()) << "no period without a sample";
    EXPECT_EQ(empty.bytes_per_s, 0.0);
}

} // namespace
