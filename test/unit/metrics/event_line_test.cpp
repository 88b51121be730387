// The node writes the event log and the metrics read it: a line from robot::event_line must mean
// to the reader what the step report meant.
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/robot/event_fields.hpp"
#include "node/robot/event_log.hpp"
#include "run/metrics/run_logs.hpp"

#include <gtest/gtest.h>

namespace swarm::metrics {
namespace {

chain::Hash hash_of(std::uint8_t byte)
{
    chain::Hash h{};
    h.fill(byte);
    return h;
}

TEST(EventLines, AnEventLineAndTheFinalLineReadBackAsTheFactsTheyReport)
{
    const chain::KeyPair key = chain::derive_robot_key(42, 0).value();
    const chain::Genesis genesis = chain::make_genesis(1, 2000, {key.public_key()}, chain::ContractParams{});
    const sync::SyncNode node(genesis, 0, 1, key, Rng(1), {});

    sync::StepReport first;
    first.messages_in = 3;
    first.messages_out = 2;
    first.head_changes = {{hash_of(0x11), 4, false}, {hash_of(0x12), 5, true}};
    first.sealed = {hash_of(0x12)};
    first.sent = {chain::Transaction{{}, 7, chain::ConfirmFire{0}, {}}};
    first.dropped = {{2, sync::DropReason::flood, "over 64"}};
    first.reverted = {{5, chain::ConfirmArrival{0}, chain::CallError::not_in_r_async},
                      {6, chain::ConfirmFire{0}, chain::CallError::duplicate_confirmation}};
    robot::RobotEvents first_robot;
    first_robot.requests = {std::string(robot::values::report_fire)};
    first_robot.report_at = chain::Location{1234, -567};
    first_robot.byzantine = {{std::string(robot::deeds::false_fire), 1}};
    first_robot.glbs = {std::string(robot::values::sync_ready), std::string(robot::values::extinguisher)};
    first_robot.switch_block = std::optional<chain::Hash>(hash_of(0xab));
    first_robot.ready_block = std::optional<chain::Hash>(hash_of(0xcd));
    first_robot.ready_ms = 94800;
    first_robot.trigger_ms = 104800;
    first_robot.behaviour = Behaviour::extinguish;
    first_robot.water = true;
    first_robot.network = {1, 2, 3};

    robot::RobotEvents second_robot;
    second_robot.requests = {std::string(robot::values::confirm_fire), std::string(robot::values::confirm_arrival)};
    second_robot.glbs_lost = {std::string(robot::values::extinguisher)};
    second_robot.ready_block = std::optional<chain::Hash>(); // the head has none now

    const std::string text = robot::event_line(950, 95000, first, first_robot) + "\n" +
                             robot::event_line(960, 96000, {}, second_robot) + "\n" + robot::final_line(2000, node) +
                             "\n";
    const RobotRecord r = parse_robot_events(text, 0, "node-0.jsonl");

    EXPECT_EQ(r.reports, (std::vector<RobotRecord::Report>{{950, PlaceMm{1234, -567}, true}}));
    EXPECT_EQ(r.confirm, 960u);
    EXPECT_EQ(r.arrival, 960u);
    EXPECT_EQ(r.switch_views, (std::vector<BlockView>{{950, chain::to_hex(hash_of(0xab))}}));
    EXPECT_EQ(r.ready_views, (std::vector<BlockView>{{950, chain::to_hex(hash_of(0xcd))}, {960, std::nullopt}}));
    EXPECT_EQ(r.shot_views, (std::vector<RobotRecord::ShotView>{{950, 94800, true}, {960, std::nullopt, false}}));
    EXPECT_EQ(r.reverted, 2);
    ASSERT_TRUE(r.final.has_value());
    EXPECT_EQ(r.final->height, node.tree().height());
    EXPECT_EQ(r.final->head, chain::to_hex(node.tree().head_hash()));
    EXPECT_EQ(r.final->td, node.tree().total_difficulty());
    EXPECT_EQ(r.final->address, chain::to_hex(node.address()));
    EXPECT_FALSE(r.final->fire.has_value()) << "the genesis knows no fire";
}

} // namespace
} // namespace swarm::metrics
