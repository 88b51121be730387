// The named TopicQos factories: a robot's sensors reach that robot's partition and no other, its
// chain messages and its actuation leave from its own, an inbox or observer pattern matches every robot's, and the
// chain topics keep what they must.
#include "msgs/participant.hpp"

#include <gtest/gtest.h>

#include <fnmatch.h>

#include <cstdint>
#include <set>
#include <string>

namespace swarm::dds {
namespace {

constexpr std::uint32_t some_robots[] = {0, 1, 2, 7, 10, 20, 99, 999};

/// Whether a DDS partition pattern matches a partition name (DDS partitions match as fnmatch).
bool partition_matches(const std::string& pattern, const std::string& name)
{
    return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

TEST(TopicQos, ARobotsChainMessagesAndItsStateAreInThatRobotsPartition)
{
    for (const std::uint32_t k : some_robots) {
        SCOPED_TRACE(k);
        EXPECT_FALSE(robot_partition(k).empty()) << "the empty partition is everyone's";
        EXPECT_EQ(TopicQos::chain_from(k).partition, robot_partition(k));
        EXPECT_EQ(TopicQos::robot_state(k).partition, robot_partition(k));
    }
}

TEST(TopicQos, DistinctRobotsHaveDistinctPartitionsThatNoneOfTheOthersMatch)
{
    std::set<std::string> partitions;
    for (const std::uint32_t k : some_robots)
        partitions.insert(robot_partition(k));
    EXPECT_EQ(partitions.size(), std::size(some_robots));
    for (const std::uint32_t a : some_robots)
        for (const std::uint32_t b : some_robots) {
            if (a != b) {
                EXPECT_FALSE(partition_matches(robot_partition(a), robot_partition(b))) << a << " sees " << b;
            }
        }
}

TEST(TopicQos, TheObserversPatternMatchesEveryRobotsPartitionAndOnlyThose)
{
    EXPECT_EQ(TopicQos::chain_observer().partition, every_robot_partition);
    EXPECT_EQ(TopicQos::chain_inbox().partition, every_robot_partition);
    for (const std::uint32_t k : some_robots)
        EXPECT_TRUE(partition_matches(every_robot_partition, robot_partition(k))) << k;
    EXPECT_FALSE(partition_matches(every_robot_partition, "")) << "the default partition's topics";
    EXPECT_FALSE(partition_matches(every_robot_partition, TopicQos{}.partition));
    EXPECT_EQ(TopicQos::per_robot_state(21).partition, every_robot_partition);
}

TEST(TopicQos, ChainMessagesAreKeptDeepForAReaderThatMatchesLate)
{
    // A neighbour's inbox may match a robot's writer after its first samples to it
    // (msgs/participant.hpp): transient-local, on both sides, with a history deep enough for
    // several ticks of messages to every neighbour, where a state topic keeps its last one.
    for (const std::uint32_t k : some_robots) {
        const auto q = TopicQos::chain_from(k);
        EXPECT_TRUE(q.transient_local) << k;
        EXPECT_GE(q.depth, 256) << k;
        EXPECT_GT(q.depth, TopicQos::robot_state(k).depth) << k;
        EXPECT_EQ(q.max_instances, 1) << k;
    }
    EXPECT_TRUE(TopicQos::chain_inbox().transient_local);
    EXPECT_EQ(TopicQos::chain_inbox().depth, TopicQos::chain_from(0).depth);
}

TEST(TopicQos, AChainObserverIsVolatileSoItCountsOnlyTheTrafficSinceItJoined)
{
    EXPECT_FALSE(TopicQos::chain_observer().transient_local);
}

TEST(TopicQos, AnObserverOfEveryRobotsStateKeepsOneInstancePerRobotInEveryRobotsPartition)
{
    // A robot's actuation is in its own partition, which DDS Security lets it alone write
    // (docs/security.md): an observer of every robot's state reads them all.
    const auto q = TopicQos::per_robot_state(21);
    EXPECT_EQ(q.max_instances, 21);
    EXPECT_TRUE(q.transient_local);
    for (const std::uint32_t k : some_robots)
        EXPECT_TRUE(partition_matches(q.partition, robot_partition(k))) << k;
}

} // namespace
} // namespace swarm::dds
