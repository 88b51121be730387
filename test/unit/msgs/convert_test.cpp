#include "msgs/convert.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace swarm::dds {
namespace {

TEST(Convert, SensorsRoundTripKeepsEveryField)
{
    SensorReadings r;
    r.tick = 42;
    r.pose = Pose{0.5, -1.25, 2.0};
    for (std::size_t i = 0; i < proximity_sensor_count; ++i)
        r.proximity[i] = 0.1 * static_cast<double>(i);
    r.ground = {1.0, 0.0, 1.0};
    r.neighbours = {RabReading{3, 0.2, -0.5}, RabReading{9, 0.39, 3.0}};
    const auto msg = to_msg(7, r);
    EXPECT_EQ(msg.robot_id(), 7u);
    EXPECT_EQ(from_msg(msg), r);
}

TEST(Convert, ActuationRoundTrip)
{
    Actuation a{0.1, -0.05, true, Behaviour::navigate_to_fire};
    const auto msg = to_msg(4, 17, a, {{2, 3}, {9, 1}});
    EXPECT_EQ(msg.tick(), 17);
    ASSERT_EQ(msg.chain_sent().size(), 2u);
    EXPECT_EQ(msg.chain_sent()[0].sender(), 4u);
    EXPECT_EQ(msg.chain_sent()[0].receiver(), 2u);
    EXPECT_EQ(msg.chain_sent()[0].count(), 3u);
    EXPECT_EQ(msg.chain_sent()[1].receiver(), 9u);
    ASSERT_TRUE(from_msg(msg).has_value());
    EXPECT_EQ(*from_msg(msg), a);
}

TEST(Convert, ActuationWithNonFiniteSpeedOrUnknownBehaviourIsRejected)
{
    auto msg = to_msg(1, 0, Actuation{}, {});
    msg.left_speed(std::numeric_limits<double>::quiet_NaN());
    EXPECT_FALSE(from_msg(msg).has_value());
    msg = to_msg(1, 0, Actuation{}, {});
    msg.behaviour(200);
    EXPECT_FALSE(from_msg(msg).has_value());
}

} // namespace
} // namespace swarm::dds
