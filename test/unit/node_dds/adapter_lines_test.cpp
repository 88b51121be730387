// The adapter's own lines, byte for byte: the metrics and the benchmarks read them.
#include "node/dds/adapter_lines.hpp"

#include "node/robot/event_record.hpp"

#include <gtest/gtest.h>

namespace swarm::node {
namespace {

TEST(AdapterLines, ABarrierGivenUpNamesItsTickAndSenders)
{
    EXPECT_EQ(barrier_gave_up_line(42, {3}), R"({"tick":42,"barrier_gave_up_on":[3]})");
    EXPECT_EQ(barrier_gave_up_line(7, {1, 4, 2}), R"({"tick":7,"barrier_gave_up_on":[1,4,2]})");
}

TEST(AdapterLines, AWireDropNamesItsReasonAndCount)
{
    EXPECT_EQ(wire_dropped_line(12, "unknown_kind", 3),
              R"({"tick":12,"wire_dropped":{"reason":"unknown_kind","count":3}})");
}

TEST(AdapterLines, EachIsAnEventRecordThatReadsBackToItsBytes)
{
    chain::Hash head{};
    head[5] = 0x7f;
    for (const std::string& line :
         {barrier_gave_up_line(7, {1, 4, 2}), wire_dropped_line(12, "unknown_kind", 3), restart_line(478, 10, head, 9)})
        EXPECT_EQ(record::encode(record::decode<robot::EventRecord>(parse_json(line))), line);
    const auto restart = record::decode<robot::EventRecord>(parse_json(restart_line(478, 10, head, 9))).restart;
    ASSERT_TRUE(restart);
    EXPECT_EQ(restart->reloaded_blocks, 10u);
}

TEST(AdapterLines, TheStatsAreOneObjectOfFourCountsAndTheProcesssCpu)
{
    EXPECT_EQ(
        stats_json({.ticks = 6001,
                    .actuations_out = 5800,
                    .chain_messages_out = 123456,
                    .chain_bytes_out = 18446744073709551615u,
                    .restart = std::nullopt,
                    .process_cpu_until_first_tick_s = 1.25,
                    .process_cpu_s = 9.5}),
        R"({"ticks":6001,"actuations_out":5800,"chain_messages_out":123456,"chain_bytes_out":18446744073709551615,)"
        R"("process_cpu_s":{"until_first_tick":1.25,"total":9.5}})");
}

TEST(AdapterLines, ARestartedNodeSaysSoInItsLogAndItsStats)
{
    chain::Hash head{};
    head[0] = 0xab;
    head[31] = 0x01;
    EXPECT_EQ(restart_line(478, 10, head, 9), R"({"tick":478,"restart":{"reloaded_blocks":10,"height":9,"head":"ab)" +
                                                  std::string(60, '0') + R"(01"}})");
    EXPECT_EQ(
        stats_json({.ticks = 900,
                    .chain_messages_out = 44,
                    .chain_bytes_out = 5056,
                    .restart = TrafficStats::Restart{478, 10}}),
        R"({"ticks":900,"actuations_out":0,"chain_messages_out":44,"chain_bytes_out":5056,"process_cpu_s":{"until_first_tick":0,)"
        R"("total":0},"restart":{"tick":478,"reloaded_blocks":10}})");
}

} // namespace
} // namespace swarm::node
