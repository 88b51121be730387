// The event log's text (node/robot/event_log.hpp), which swarm-metrics parses and the DDS and
// in-process runs must write byte for byte alike: no line for a quiet tick, every field of a busy
// one in its fixed order, the final line; and head_glbs_blocks, the head chain's switch and ready
// blocks, on chains built block by block.
#include "../consensus/chain_fixture.hpp"
#include "node/robot/event_log.hpp"
#include "node/robot/run_chain.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::robot {
namespace {

chain::Hash filled(std::uint8_t byte)
{
    chain::Hash h;
    h.fill(byte);
    return h;
}

const std::string hash_a(64, 'a');
const std::string hash_5(64, '5');
const std::string hash_b(64, 'b');

TEST(EventLine, AQuietTickHasNoLine)
{
    EXPECT_EQ(event_line(5, 500, sync::StepReport{}), "");
    EXPECT_EQ(event_line(5, 500, sync::StepReport{}, RobotEvents{}), "");
}

TEST(EventLine, ABusyTickWritesEveryFieldInItsFixedOrder)
{
    sync::StepReport r;
    r.messages_in = 3;
    r.messages_out = 2;
    r.head_changes.push_back({filled(0xaa), 7, true});
    r.sealed.push_back(filled(0xaa));
    chain::Transaction tx;
    tx.nonce = 4;
    tx.call = chain::ConfirmFire{0};
    r.sent.push_back(tx);
    r.dropped.push_back({5, sync::DropReason::flood, "over 64"});
    r.reverted.push_back({4, chain::ConfirmFire{0}, chain::CallError::unknown_fire});
    RobotEvents robot;
    robot.network.lost = 1;
    robot.requests = {"confirm_fire"};
    robot.glbs = {"async_switched", "in_r_async"};
    robot.switch_block = std::optional<chain::Hash>(filled(0x55));
    robot.ready_block = std::optional<chain::Hash>(); // a reorg took the ready block away
    robot.behaviour = Behaviour::navigate_to_fire;
    robot.water = false;
    EXPECT_EQ(event_line(7, 700, r, robot),
              "{\"tick\":7,\"t_ms\":700,\"in\":3,\"out\":2,\"head\":[{\"hash\":\"" + hash_a +
                  "\",\"height\":7,\"reorg\":true}],\"sealed\":[\"" + hash_a +
                  "\"],\"tx\":[{\"nonce\":4,\"call\":\"confirm_fire\"}],"
                  "\"dropped\":[{\"from\":5,\"reason\":\"flood\",\"detail\":\"over 64\"}],"
                  "\"reverted\":[{\"nonce\":4,\"call\":\"confirm_fire\",\"reason\":\"unknown_fire\"}],"
                  "\"net\":{\"lost\":1,\"cut\":0,\"overflow\":0},\"request\":[\"confirm_fire\"],"
                  "\"glbs\":[\"async_switched\",\"in_r_async\"],\"switch_block\":\"" +
                  hash_5 + "\",\"ready_block\":null,\"behaviour\":\"navigate_to_fire\",\"water\":\"off\"}");
}

TEST(EventLine, ANewReadyBlockComesWithItsTimestampAndTrigger)
{
    RobotEvents robot;
    robot.glbs_lost = {"extinguisher"};
    robot.ready_block = std::optional<chain::Hash>(filled(0xbb));
    robot.ready_ms = 60'000;
    robot.trigger_ms = 70'000;
    robot.water = true;
    EXPECT_EQ(event_line(9, 900, sync::StepReport{}, robot),
              "{\"tick\":9,\"t_ms\":900,\"in\":0,\"out\":0,\"glbs_lost\":[\"extinguisher\"],\"ready_block\":\"" +
                  hash_b + "\",\"ready_ms\":60000,\"trigger_ms\":70000,\"water\":\"on\"}");
}

TEST(EventLine, NetworkLossesAloneMakeALine)
{
    RobotEvents robot;
    robot.network.cut = 2;
    EXPECT_EQ(event_line(3, 300, sync::StepReport{}, robot),
              "{\"tick\":3,\"t_ms\":300,\"in\":0,\"out\":0,\"net\":{\"lost\":0,\"cut\":2,\"overflow\":0}}");
}

TEST(EventLine, AReportAQueueOverflowAndASwitchBlockTheHeadNoLongerHasAreWrittenToo)
{
    // The line the ostream-built writer wrote, byte for byte, for the fields the busy tick above
    // leaves out: a report_fire call, the overflow count, a switch block gone (null).
    sync::StepReport report;
    report.messages_in = 1;
    report.sent = {chain::Transaction{{}, 0, chain::ReportFire{}, {}}};
    report.dropped = {{2, sync::DropReason::flood, "over 64"}};
    RobotEvents robot;
    robot.network = {0, 0, 1};
    robot.switch_block = std::optional<chain::Hash>();
    robot.water = false;
    EXPECT_EQ(event_line(12, 1200, report, robot),
              "{\"tick\":12,\"t_ms\":1200,\"in\":1,\"out\":0,\"tx\":[{\"nonce\":0,\"call\":\"report_fire\"}],"
              "\"dropped\":[{\"from\":2,\"reason\":\"flood\",\"detail\":\"over 64\"}],"
              "\"net\":{\"lost\":0,\"cut\":0,\"overflow\":1},\"switch_block\":null,\"water\":\"off\"}");
}

TEST(FinalLine, ARobotWhoseChainKnowsNoFireNamesItsHeadAndAddress)
{
    ScenarioConfig config;
    config.swarm.robots = 3;
    auto identity = run_chain(config);
    const sync::SyncNode node(identity.genesis, 1, 3, identity.keys[1], Rng(1, 2));
    const auto& tree = node.tree();
    EXPECT_EQ(final_line(2999, node), "{\"tick\":2999,\"final\":{\"height\":0,\"head\":\"" +
                                          chain::to_hex(tree.head_hash()) + "\",\"td\":0,\"address\":\"" +
                                          chain::to_hex(identity.keys[1].address()) + "\",\"genesis\":\"" +
                                          chain::to_hex(chain::genesis_hash(identity.genesis)) + "\",\"fire\":null}}");
}

// Seven sealers (|R_async| = 7, |R_sync| = 6 under the default contract), each block sealed in turn.
class HeadGlbsBlocks : public ::testing::Test {
protected:
    chain::Hash seal_next(std::vector<chain::Transaction> txs)
    {
        const chain::BlockNumber n = tree.height() + 1;
        const auto block = fixture.child(tree, tree.head_hash(), fixture.in_turn_for(n), n * 2000, std::move(txs));
        EXPECT_EQ(tree.add(block, n * 2000).status, chain::AddStatus::accepted);
        return chain::block_hash(block);
    }

    chain::test::ChainFixture fixture{7};
    chain::BlockTree tree{fixture.genesis};
};

TEST_F(HeadGlbsBlocks, AreTheHeadChainsBlocksThatSwitchedTheFireAndMadeItReady)
{
    EXPECT_EQ(head_glbs_blocks(tree), GlbsBlocks{}) << "no fire";
    std::vector<chain::Transaction> reports{fixture.tx(0, 0, chain::ReportFire{chain::Location{100, 200}})};
    for (std::size_t i = 1; i < 7; ++i)
        reports.push_back(fixture.tx(i, 0, chain::ConfirmFire{0}));
    const auto switched = seal_next(reports);
    seal_next({});
    EXPECT_EQ(head_glbs_blocks(tree), (GlbsBlocks{switched, std::nullopt}));
    std::vector<chain::Transaction> arrivals;
    for (std::size_t i = 0; i < 6; ++i)
        arrivals.push_back(fixture.tx(i, 1, chain::ConfirmArrival{0}));
    const auto ready = seal_next(arrivals);
    seal_next({});
    EXPECT_EQ(head_glbs_blocks(tree), (GlbsBlocks{switched, ready}));
}

} // namespace
} // namespace swarm::robot
