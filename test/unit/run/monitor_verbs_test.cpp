// The pure parts of swarm-monitor's ROS 2 verbs: echo --field picks one field of a sample, hz
// and bw give the rate, the spread of the period and the sizes of a topic's samples, and info
// lays a topic's endpoints out as ros2 topic info -v.
#include "run/monitor/field.hpp"
#include "run/monitor/rates.hpp"
#include "run/monitor/topic_info.hpp"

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

TEST(TopicInfo, CountsWritersAndReadersAndWithVerboseListsEachWithItsQosWritersFirst)
{
    TopicInfo info{"swarm/tick", "swarm_msgs::ClockTick", {}};
    EndpointInfo reader{.writer = false,
                        .gid = "01.0f.aa|0.0.2.7",
                        .participant = "",
                        .partitions = {"swarm/00000000000000aa"},
                        .reliability = "BEST_EFFORT",
                        .durability = "VOLATILE",
                        .liveliness = "AUTOMATIC",
                        .lease_s = std::nullopt,
                        .deadline_s = std::nullopt,
                        .lifespan_s = std::nullopt};
    EndpointInfo writer = reader;
    writer.writer = true;
    writer.gid = "01.0f.bb|0.0.1.3";
    writer.participant = "swarm-world";
    writer.reliability = "RELIABLE";
    writer.lease_s = 2.5;
    info.endpoints = {reader, writer};
    EXPECT_EQ(topic_info_text(info, false), "Type: swarm_msgs::ClockTick\nPublisher count: 1\nSubscription count: 1\n");
    EXPECT_EQ(topic_info_text(info, true), "Type: swarm_msgs::ClockTick\n"
                                           "Publisher count: 1\n"
                                           "\n"
                                           "Participant name: swarm-world\n"
                                           "Topic type: swarm_msgs::ClockTick\n"
                                           "Endpoint type: PUBLISHER\n"
                                           "GID: 01.0f.bb|0.0.1.3\n"
                                           "Partitions: swarm/00000000000000aa\n"
                                           "QoS profile:\n"
                                           "  Reliability: RELIABLE\n"
                                           "  History (Depth): UNKNOWN\n"
                                           "  Durability: VOLATILE\n"
                                           "  Lifespan: Infinite\n"
                                           "  Deadline: Infinite\n"
                                           "  Liveliness: AUTOMATIC\n"
                                           "  Liveliness lease duration: 2500000000 nanoseconds\n"
                                           "\n"
                                           "Subscription count: 1\n"
                                           "\n"
                                           "Participant name: (not yet discovered)\n"
                                           "Topic type: swarm_msgs::ClockTick\n"
                                           "Endpoint type: SUBSCRIPTION\n"
                                           "GID: 01.0f.aa|0.0.2.7\n"
                                           "Partitions: swarm/00000000000000aa\n"
                                           "QoS profile:\n"
                                           "  Reliability: BEST_EFFORT\n"
                                           "  History (Depth): UNKNOWN\n"
                                           "  Durability: VOLATILE\n"
                                           "  Lifespan: Infinite\n"
                                           "  Deadline: Infinite\n"
                                           "  Liveliness: AUTOMATIC\n"
                                           "  Liveliness lease duration: Infinite\n"
                                           "\n");
}

} // namespace
