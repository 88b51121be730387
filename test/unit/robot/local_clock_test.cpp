// A robot's own clock (issue 14, node/robot/local_clock.hpp): the shared clock without
// clock.drift; with it, a seeded offset and rate error per robot, within their bounds.
#include "node/robot/local_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace swarm::robot {
namespace {

ClockConfig drifting(double max_offset, double max_ppm)
{
    ClockConfig c;
    c.drift = true;
    c.max_offset = max_offset;
    c.max_rate_error = max_ppm;
    return c;
}

TEST(LocalClock, WithoutDriftARobotReadsTheSharedClock) { EXPECT_FALSE(LocalClock::of(ClockConfig{}, 1, 3)); }

TEST(LocalClock, EachRobotHasItsOwnSeededOffsetAndRateWithinTheirBounds)
{
    std::set<double> offsets;
    for (RobotId id = 0; id < 50; ++id) {
        const auto c = LocalClock::of(drifting(0.5, 100.0), 7, id);
        ASSERT_TRUE(c);
        EXPECT_LE(std::abs(c->offset()), 0.5) << id;
        EXPECT_LE(std::abs(c->rate_ppm()), 100.0 + 1e-9) << id;
        offsets.insert(c->offset());
        const auto again = LocalClock::of(drifting(0.5, 100.0), 7, id);
        EXPECT_EQ(again->offset(), c->offset()) << "a function of (config, seed)";
        EXPECT_EQ(again->rate_ppm(), c->rate_ppm());
    }
    EXPECT_EQ(offsets.size(), 50u) << "robots do not share a clock";
    EXPECT_NE(LocalClock::of(drifting(0.5, 100.0), 8, 0)->offset(),
              LocalClock::of(drifting(0.5, 100.0), 7, 0)->offset());
}

TEST(LocalClock, ReadsOffsetPlusWorldTimeAtItsRateInWholeMillisecondsNeverBeforeZero)
{
    const LocalClock fast(0.25, 200.0);
    EXPECT_DOUBLE_EQ(fast.seconds(0.0), 0.25);
    EXPECT_NEAR(fast.seconds(1000.0), 0.25 + 1000.2, 1e-9);
    EXPECT_EQ(fast.ms(1000.0), 1'000'450u);
    const LocalClock behind(-0.3, 0.0);
    EXPECT_EQ(behind.ms(0.1), 0u) << "the genesis is at 0";
    EXPECT_EQ(behind.ms(1.0), 700u);
}

} // namespace
} // namespace swarm::robot
