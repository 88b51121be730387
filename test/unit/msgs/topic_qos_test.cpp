// The named TopicQos factories: what each topic keeps and where it is delivered.
#include "msgs/participant.hpp"

#include <gtest/gtest.h>

namespace swarm::dds {
namespace {

TEST(TopicQos, TheDefaultIsAStateTopicKeepingTheLastSampleForLateJoiners)
{
    const TopicQos q;
    EXPECT_EQ(q.depth, 1);
    EXPECT_EQ(q.max_instances, 1);
    EXPECT_TRUE(q.transient_local);
    EXPECT_EQ(q.partition, "");
}

TEST(TopicQos, ARobotsStateIsTheDefaultInThatRobotsPartition)
{
    const auto q = TopicQos::robot_state(7);
    EXPECT_EQ(q.depth, 1);
    EXPECT_EQ(q.max_instances, 1);
    EXPECT_TRUE(q.transient_local);
    EXPECT_EQ(q.partition, "robot/7");
}

TEST(TopicQos, APerRobotStateKeepsOneInstancePerRobotInNoPartition)
{
    const auto q = TopicQos::per_robot_state(21);
    EXPECT_EQ(q.depth, 1);
    EXPECT_EQ(q.max_instances, 21);
    EXPECT_TRUE(q.transient_local);
    EXPECT_EQ(q.partition, "");
}

TEST(TopicQos, ChainMessagesToARobotAreDeepAndTransientLocalInItsPartition)
{
    const auto q = TopicQos::chain_to(3);
    EXPECT_EQ(q.depth, 256);
    EXPECT_EQ(q.max_instances, 1);
    EXPECT_TRUE(q.transient_local);
    EXPECT_EQ(q.partition, robot_partition(3));
}

TEST(TopicQos, AChainObserverIsVolatileAndSeesEveryRobotsPartition)
{
    const auto q = TopicQos::chain_observer();
    EXPECT_EQ(q.depth, 256);
    EXPECT_EQ(q.max_instances, 1);
    EXPECT_FALSE(q.transient_local);
    EXPECT_EQ(q.partition, "robot/*");
}

} // namespace
} // namespace swarm::dds
