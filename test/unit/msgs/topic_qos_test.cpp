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

// What Fast DDS is given, not what TopicQos says: a late-matching reader gets a writer's past
// samples only when both ends are transient-local, and only as many as the writer's history and
// resource limits hold.

TEST(TopicQos, ChainMessagesAreKeptDeepForAReaderThatMatchesLate)
{
    // A neighbour's inbox may match a robot's writer after its first samples to it: several
    // ticks of messages to every neighbour must still be in the writer's history then, and
    // reliably sent, where a state topic keeps its last sample.
    for (const std::uint32_t k : some_robots) {
        SCOPED_TRACE(k);
        fdds::DataWriterQos writer;
        apply_writer_qos(writer, TopicQos::chain_from(k));
        EXPECT_EQ(writer.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
        EXPECT_EQ(writer.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
        EXPECT_EQ(writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
        EXPECT_GE(writer.history().depth, 256);
        EXPECT_GE(writer.resource_limits().max_samples, writer.history().depth) << "the history holds its depth";
        EXPECT_GE(writer.resource_limits().max_samples_per_instance, writer.history().depth);

        fdds::DataWriterQos state;
        apply_writer_qos(state, TopicQos::robot_state(k));
        EXPECT_EQ(state.history().depth, 1);
    }
    fdds::DataReaderQos inbox;
    apply_reader_qos(inbox, TopicQos::chain_inbox());
    EXPECT_EQ(inbox.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS) << "else it asks for no past sample";
    EXPECT_EQ(inbox.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_GE(inbox.resource_limits().max_samples, 256) << "else the past samples overflow it";
}

TEST(TopicQos, AChainObserverIsVolatileSoItCountsOnlyTheTrafficSinceItJoined)
{
    fdds::DataReaderQos observer;
    apply_reader_qos(observer, TopicQos::chain_observer());
    EXPECT_EQ(observer.durability().kind, fdds::VOLATILE_DURABILITY_QOS)
        << "a transient-local observer is sent every writer's retained history when it joins";
    EXPECT_EQ(observer.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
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
