// Byzantine robots at the chain level (issue 13), a whole swarm in-process: with robot 0's mind
// faulty in one way, the fire still goes out, every honest robot's chain is valid when checked
// block by block from genesis, and the honest event logs show the attack being refused (or, for
// lies Clique cannot refuse, seen).
#include "node/chain/block_tree.hpp"
#include "node/robot/run_chain.hpp"
#include "run/sim/in_process_swarm.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <ostream>
#include <string>

namespace {

using namespace swarm;
using swarm::run::test::scenario;
using swarm::run::test::test_run_id;

struct Attack {
    std::string kind;
    /// What an honest event log must show: a fragment of its lines; empty for withholding, whose
    /// mark is an absence (ByzantineWithhold below).
    std::string honest_sees;
    /// What the Byzantine robot's own log says it did.
    std::string liar_says;
};
void PrintTo(const Attack& a, std::ostream* os) { *os << a.kind; }

class Byzantine : public ::testing::TestWithParam<Attack> {};

/// Every block of `tree`'s canonical chain, added to a fresh tree in order, with every rule of a
/// received block: true when each is accepted.
bool valid_from_genesis(const chain::Genesis& genesis, const chain::BlockTree& tree)
{
    chain::BlockTree fresh(genesis);
    for (chain::BlockNumber n = 1; n <= tree.height(); ++n) {
        const chain::Block* block = tree.find(*tree.canonical(n));
        const auto result = fresh.add(*block, block->header.timestamp);
        if (result.status != chain::AddStatus::accepted)
            return false;
    }
    return fresh.head_hash() == tree.head_hash();
}

TEST_P(Byzantine, TheFireGoesOutEveryHonestChainIsValidAndTheAttackShows)
{
    const Attack& attack = GetParam();
    const auto config = scenario({"clock.duration=150", "byzantine=[{robot: 0, kind: " + attack.kind + "}]"});
    auto identity = robot::run_chain(config);
    const run::test::ScratchDir scratch;
    const auto dir = scratch.run_dir();
    sim::InProcessSwarm swarm(config, dir, test_run_id);
    bool fire_out = false;
    while (swarm.step())
        fire_out = fire_out || (swarm.world().last_water() && swarm.world().last_water()->put_out);
    std::map<RobotId, std::string> logs;
    for (RobotId id = 0; id < swarm.robot_count(); ++id)
        logs[id] = run::test::read_file(dir.event_log(id));
    EXPECT_TRUE(fire_out) << attack.kind << ": the switch did not complete";
    std::string honest;
    for (RobotId id = 1; id < swarm.robot_count(); ++id) {
        EXPECT_TRUE(valid_from_genesis(identity.genesis, swarm.robot(id).chain().tree())) << "robot " << id;
        honest += logs[id];
    }
    if (!attack.honest_sees.empty()) {
        EXPECT_NE(honest.find(attack.honest_sees), std::string::npos) << attack.kind << ": no honest log shows it";
    }
    EXPECT_NE(logs[0].find(attack.liar_says), std::string::npos) << attack.kind << ": the liar did nothing";
}

INSTANTIATE_TEST_SUITE_P(
    ChainLevel, Byzantine,
    ::testing::Values(Attack{"forged_seal", R"("reason":"invalid_block","detail":"bad_seal")", R"("forged":)"},
                      Attack{"out_of_turn", R"("reason":"invalid_block","detail":"recently_signed")",
                             R"("sealed_out_of_turn":1)"},
                      Attack{"spam", R"("pool_refused":{"sender_full":)", R"("spammed":16)"},
                      Attack{"withhold", "", R"("withheld":)"},
                      Attack{"equivocate", R"("equivocation":[{"sealer":")", R"("equivocated":1)"}),
    [](const auto& param_info) { return param_info.param.kind; });

TEST(ByzantineWithhold, NoBlockTheWithholderSealedReachesAnHonestChain)
{
    const auto config = scenario({"clock.duration=60", "byzantine=[{robot: 0, kind: withhold}]"});
    auto identity = robot::run_chain(config);
    const chain::Address liar = identity.keys[0].address();
    const run::test::ScratchDir scratch;
    sim::InProcessSwarm swarm(config, scratch.run_dir(), test_run_id);
    while (swarm.step()) {
    }
    std::size_t own = 0;
    const auto& its_tree = swarm.robot(0).chain().tree();
    for (chain::BlockNumber n = 1; n <= its_tree.height(); ++n)
        own += its_tree.find(*its_tree.canonical(n))->header.sealer == liar ? 1 : 0;
    ASSERT_GT(own, 0u) << "the withholder sealed nothing: the test would prove nothing";
    for (RobotId id = 1; id < swarm.robot_count(); ++id) {
        const auto& tree = swarm.robot(id).chain().tree();
        for (chain::BlockNumber n = 1; n <= tree.height(); ++n)
            EXPECT_NE(tree.find(*tree.canonical(n))->header.sealer, liar) << "robot " << id << ", block " << n;
    }
}

/// Runs the default scenario (150 s) with robot 0 reporting a fire where it stands at tick 0;
/// true when the real fire went out.
bool fire_out_despite_a_false_report(int witnesses)
{
    const auto config = scenario({"clock.duration=150", "glbs.witnesses=" + std::to_string(witnesses),
                                  "byzantine=[{robot: 0, kind: false_fire}]"});
    const run::test::ScratchDir scratch("-" + std::to_string(witnesses));
    sim::InProcessSwarm swarm(config, scratch.run_dir(), test_run_id);
    const Vec2 lie = swarm.world().pose(0).position();
    EXPECT_GT((lie - swarm.world().fire().centre).norm(), 1.0) << "the lie must be far from the fire";
    bool out = false;
    while (swarm.step()) {
        out = out || (swarm.world().last_water() && swarm.world().last_water()->put_out);
    }
    if (witnesses > 1) {
        for (RobotId id = 1; id < swarm.robot_count(); ++id) {
            const auto fire = swarm.robot(id).chain().tree().head_state().contract().counted_fire();
            EXPECT_TRUE(fire && fire->id != 0) << "robot " << id << " acts on the lie";
        }
    }
    return out;
}

TEST(ByzantineFalseFire, OneLiarBreaksThePapersSwitchAndTwoWitnessesDefendIt)
{
    EXPECT_FALSE(fire_out_despite_a_false_report(1)) << "without the defence the swarm goes to the lie";
    EXPECT_TRUE(fire_out_despite_a_false_report(2)) << "a fire counts only once a second robot saw it";
}

struct FalseArrival {
    bool fire_out = false;
    /// The liar's arrival came on an honest robot's chain while the liar was over 1 m from the fire.
    bool counted_far = false;
    std::string liar_log;
};

/// The default scenario (200 s) with robot 0 a false arriver: it claims its arrival as soon as
/// its chain puts it in R_async, and stays away. With this seed its chain does.
FalseArrival run_false_arrival(int witnesses)
{
    const RobotId liar = 0;
    const auto config = scenario({"seed=30", "clock.duration=200", "glbs.witnesses=" + std::to_string(witnesses),
                                  "byzantine=[{robot: 0, kind: false_arrival}]"});
    auto identity = robot::run_chain(config);
    const chain::Address address = identity.keys[liar].address();
    const run::test::ScratchDir scratch("-" + std::to_string(witnesses));
    const auto dir = scratch.run_dir();
    sim::InProcessSwarm swarm(config, dir, test_run_id);
    const RobotId honest = 1;
    FalseArrival out;
    std::optional<double> counted_away; // the liar's distance from the fire when its arrival first counted
    while (swarm.step()) {
        out.fire_out = out.fire_out || (swarm.world().last_water() && swarm.world().last_water()->put_out);
        const auto fire = swarm.robot(honest).chain().tree().head_state().contract().counted_fire();
        const bool arrived =
            fire && std::find(fire->arrivals.begin(), fire->arrivals.end(), address) != fire->arrivals.end();
        const double away = (swarm.world().pose(liar).position() - swarm.world().fire().centre).norm();
        if (arrived && !counted_away)
            counted_away = away;
    }
    out.counted_far = counted_away && *counted_away > 1.0;
    out.liar_log = run::test::read_file(dir.event_log(liar));
    EXPECT_NE(out.liar_log.find(R"("false_arrival":1)"), std::string::npos) << "the liar never claimed";
    for (RobotId id = 0; id < swarm.robot_count(); ++id) {
        if (id != liar) {
            EXPECT_TRUE(valid_from_genesis(identity.genesis, swarm.robot(id).chain().tree())) << "robot " << id;
        }
    }
    return out;
}

TEST(ByzantineFalseArrival, ThePapersSwitchCountsALiarFarFromTheFireAndAttestationsDefendIt)
{
    const auto paper = run_false_arrival(1);
    EXPECT_TRUE(paper.counted_far) << "without the defence a claim is an arrival";
    EXPECT_FALSE(paper.fire_out) << "an extinguisher that never came: too few shots";
    const auto defended = run_false_arrival(2);
    EXPECT_FALSE(defended.counted_far) << "an arrival counts only where a neighbour saw the robot";
    EXPECT_NE(defended.liar_log.find(R"("not_attested")"), std::string::npos) << "the claims revert";
    EXPECT_TRUE(defended.fire_out);
}

} // namespace
