// The S-GLBS triggers (node/trigger/trigger.hpp) on chains built block by block: the paper's
// (the robot's clock against the ready block's timestamp + Δt), chain-paced (k blocks past the
// ready block) and local agreement (a gated min-countdown flood), the last over a small network
// with nominal hops, jitter, loss and members that leave.
#include "../consensus/chain_fixture.hpp"
#include "common/rng.hpp"
#include "node/trigger/trigger.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace swarm::trigger {
namespace {

using chain::BlockTree;
using Heard = std::vector<std::pair<RobotId, sync::Countdown>>;

// Seven sealers in turn under the default contract (|R_async| 7, |R_sync| 6, R_est 4): block 1
// switches the A-GLBS, block 3 makes the S-GLBS ready with sealers 0-5 arriving in that order,
// so sealers 0-3 are the extinguishers.
class Chain : public ::testing::Test {
protected:
    static constexpr chain::BlockNumber ready_number = 3;
    static constexpr chain::TimestampMs period_ms = 2000;

    chain::Hash seal_next(BlockTree& t, std::vector<chain::Transaction> txs = {})
    {
        const chain::BlockNumber n = t.height() + 1;
        const auto block = fixture.child(t, t.head_hash(), fixture.in_turn_for(n), n * period_ms, std::move(txs));
        EXPECT_EQ(t.add(block, n * period_ms).status, chain::AddStatus::accepted);
        return chain::block_hash(block);
    }
    /// Up to the block before the ready one.
    void switch_fire(BlockTree& t)
    {
        std::vector<chain::Transaction> reports{fixture.tx(0, 0, chain::ReportFire{chain::Location{100, 200}})};
        for (std::size_t i = 1; i < 7; ++i)
            reports.push_back(fixture.tx(i, 0, chain::ConfirmFire{0}));
        seal_next(t, reports);
        seal_next(t);
    }
    chain::Hash make_ready(BlockTree& t)
    {
        std::vector<chain::Transaction> arrivals;
        for (std::size_t i = 0; i < 6; ++i)
            arrivals.push_back(fixture.tx(i, 1, chain::ConfirmArrival{0}));
        return seal_next(t, arrivals);
    }
    const chain::Address& address(std::size_t sealer) const { return fixture.sealer(sealer).address(); }
    /// Unsigned holdings of these sealers (the sync node checks signatures, not the trigger).
    std::vector<sync::Holding> holdings(std::vector<std::size_t> sealers) const
    {
        std::vector<sync::Holding> out;
        for (const auto s : sealers)
            out.push_back({address(s), {}});
        std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.holder < b.holder; });
        return out;
    }

    chain::test::ChainFixture fixture{7};
    BlockTree tree{fixture.genesis};
};

Params with(chain::Trigger kind, std::uint32_t blocks = 1, Tick hop = 1, Tick horizon = 3)
{
    // params_for: the horizon is three slowest hops, the slack the horizon less one hop.
    return Params{kind, blocks, hop, horizon, std::max<Tick>(1, horizon - hop)};
}

// --- the paper's trigger ---------------------------------------------------------------------

TEST_F(Chain, ThePapersTriggerIsTheReadyBlocksTimestampPlusTheDelayOnTheRobotsOwnClock)
{
    Trigger t(with(chain::Trigger::paper), address(0));
    switch_fire(tree);
    EXPECT_FALSE(t.step(tree, 1000.0, {}).shoot) << "not ready: never";
    make_ready(tree);
    const double trigger_s = static_cast<double>(ready_number * period_ms + 10'000) / 1000.0; // Δt 10 s
    EXPECT_FALSE(t.step(tree, trigger_s - 0.001, {}).shoot);
    // A clock a rounding error short of the trigger (2.2 s × 1000 is not 2200 in floating point)
    // is at it, so that every robot and the metrics agree on the tick.
    EXPECT_TRUE(t.step(tree, std::nextafter(trigger_s, 0.0), {}).shoot);
    EXPECT_TRUE(t.step(tree, trigger_s + 50.0, {}).shoot) << "learning late shoots at once";
}

// --- chain-paced ------------------------------------------------------------------------------

TEST_F(Chain, ChainPacedShootsAtTheFirstStepItsHeadIsKBlocksPastTheReadyBlockWhateverItsClock)
{
    Trigger t(with(chain::Trigger::chain_paced, 2), address(0));
    switch_fire(tree);
    make_ready(tree);
    EXPECT_FALSE(t.step(tree, 1e6, {}).shoot) << "the clock means nothing to it";
    seal_next(tree); // ready + 1
    EXPECT_FALSE(t.step(tree, 0.0, {}).shoot);
    EXPECT_FALSE(t.step(tree, 0.0, {}).shoot);
    seal_next(tree); // ready + 2, sealed by sealer 5: not this robot
    EXPECT_TRUE(t.step(tree, 0.0, {}).shoot);
    EXPECT_TRUE(t.step(tree, 0.0, {}).shoot);
}

TEST_F(Chain, ChainPacedASealerOfTheKthBlockWaitsOneHopForItsNeighboursToHoldIt)
{
    // Block ready + 1 = 4 is sealer 4's turn: it holds it at once, its neighbours a hop later.
    Trigger sealer(with(chain::Trigger::chain_paced, 1, 3), address(4));
    Trigger other(with(chain::Trigger::chain_paced, 1, 3), address(0));
    switch_fire(tree);
    make_ready(tree);
    seal_next(tree);
    ASSERT_EQ(tree.head().header.sealer, address(4));
    EXPECT_TRUE(other.step(tree, 0.0, {}).shoot);
    for (int s = 0; s < 3; ++s)
        EXPECT_FALSE(sealer.step(tree, 0.0, {}).shoot) << s;
    EXPECT_TRUE(sealer.step(tree, 0.0, {}).shoot);
}

TEST_F(Chain, ChainPacedCountsOnTheHeadsReadyBlockAndStartsOverOnAHeadWithout)
{
    Trigger t(with(chain::Trigger::chain_paced, 1), address(0));
    switch_fire(tree);
    BlockTree fork = tree; // the same first blocks
    make_ready(tree);
    seal_next(tree);
    EXPECT_TRUE(t.step(tree, 0.0, {}).shoot);
    // A reorg onto a chain not yet ready: nothing to shoot on; back on the first, it counts again.
    EXPECT_FALSE(t.step(fork, 0.0, {}).shoot);
    EXPECT_TRUE(t.step(tree, 0.0, {}).shoot);
}

// --- local agreement --------------------------------------------------------------------------

/// Robots that all hear each other (the robots of R_sync around one patch), each with its own
/// trigger and tree, over links whose transit is hop steps plus a seeded jitter, with a seeded
/// loss; a robot in `gone` neither says nor hears anything.
struct Swarm {
    struct InFlight {
        Tick due;
        RobotId from;
        sync::Countdown countdown;
    };
    Swarm(std::vector<Trigger> robots, std::vector<const BlockTree*> trees_, Tick hop_, Tick jitter_ = 0,
          double loss_ = 0.0, std::uint64_t seed = 1)
        : triggers(std::move(robots)), trees(std::move(trees_)), hop(hop_), jitter(jitter_), loss(loss_),
          inflight(triggers.size()), shot(triggers.size()), counting_from(triggers.size()), rng(seed)
    {
    }
    void step()
    {
        for (RobotId r = 0; r < triggers.size(); ++r) {
            Heard heard;
            auto& queue = inflight[r];
            for (auto it = queue.begin(); it != queue.end();)
                if (it->due <= now) {
                    if (!gone.count(r))
                        heard.emplace_back(it->from, it->countdown);
                    it = queue.erase(it);
                } else {
                    ++it;
                }
            if (gone.count(r))
                continue;
            if (const auto it = deaf_until.find(r); it != deaf_until.end() && now < it->second)
                heard.clear();
            auto out = triggers[r].step(*trees[r], 0.0, heard);
            refused.outsider += out.refused.outsider;
            refused.too_low += out.refused.too_low;
            if (out.shoot && !shot[r])
                shot[r] = now;
            if (!out.say)
                continue;
            out.say->signer = addresses[r]; // the sync node signs it (its signatures are checked there)
            if (liars.count(r))
                out.say->steps = 0; // false_countdown
            if (out.say->steps && !counting_from[r])
                counting_from[r] = now;
            for (RobotId q = 0; q < triggers.size(); ++q) {
                const bool lost = rng.uniform01() < loss;
                const Tick late =
                    jitter > 0 ? static_cast<Tick>(rng.uniform(0.0, static_cast<double>(jitter) + 1.0)) : 0;
                if (q != r && !lost)
                    inflight[q].push_back(InFlight{now + hop + late, r, *out.say});
            }
        }
        ++now;
    }
    void run(Tick steps)
    {
        for (Tick k = 0; k < steps; ++k)
            step();
    }
    /// The steps at which the robots in `who` shot; nullopt entries for those that did not.
    std::set<std::optional<Tick>> shots(const std::vector<RobotId>& who) const
    {
        std::set<std::optional<Tick>> out;
        for (const RobotId r : who)
            out.insert(shot[r]);
        return out;
    }

    std::vector<Trigger> triggers;
    std::vector<const BlockTree*> trees;
    Tick hop, jitter;
    double loss;
    std::vector<std::vector<InFlight>> inflight;
    std::vector<std::optional<Tick>> shot;
    std::set<RobotId> gone;
    std::set<RobotId> liars;                        ///< say 0 from their first countdown on
    std::map<RobotId, Tick> deaf_until;             ///< hears nothing before that step
    std::vector<chain::Address> addresses;          ///< robot r signs as addresses[r]
    std::vector<std::optional<Tick>> counting_from; ///< the step each robot first said a count
    Refused refused;
    Rng rng;
    Tick now = 0;
};

class Local : public Chain {
protected:
    void SetUp() override
    {
        switch_fire(tree);
        lagging = tree; // has not received the ready block yet
        make_ready(tree);
    }
    /// Robots 0-5 are sealers 0-5 (R_sync; 0-3 the extinguishers), all on `tree`.
    Swarm swarm(Tick hop, Tick horizon, Tick jitter = 0, double loss = 0.0, std::uint64_t seed = 1)
    {
        std::vector<Trigger> robots;
        std::vector<const BlockTree*> trees;
        for (std::size_t i = 0; i < 6; ++i) {
            robots.emplace_back(with(chain::Trigger::local, 1, hop, horizon), address(i));
            trees.push_back(&tree);
        }
        Swarm s(std::move(robots), std::move(trees), hop, jitter, loss, seed);
        for (std::size_t i = 0; i < 6; ++i)
            s.addresses.push_back(address(i));
        return s;
    }
    const std::vector<RobotId> extinguishers{0, 1, 2, 3};
    BlockTree lagging{fixture.genesis};
};

TEST_F(Local, OverNominalHopsEveryExtinguisherShootsInOneStepOnceEachIsKnownToHoldTheReadyBlock)
{
    auto s = swarm(2, 6);
    s.run(40);
    const auto shots = s.shots(extinguishers);
    ASSERT_EQ(shots.size(), 1u) << "one step for all";
    ASSERT_TRUE(*shots.begin());
    // Step 0 everyone says it holds the block; at step 2 (one hop) each has heard all four and
    // starts counting from 6: the shot is at step 8, no clock read and no Δt chosen.
    EXPECT_EQ(**shots.begin(), 8u);
    EXPECT_TRUE(s.shots({4, 5}).count(std::optional<Tick>{8u})) << "the others' triggers agree, they do not shoot";
}

TEST_F(Local, TheCountdownWaitsForTheLastExtinguisherToHoldTheReadyBlock)
{
    auto s = swarm(1, 3);
    s.trees[2] = &lagging;
    s.run(20);
    EXPECT_EQ(s.shots(extinguishers), std::set<std::optional<Tick>>{std::nullopt}) << "nobody counts without it";
    s.trees[2] = &tree; // its chain caught up at step 20
    s.run(20);
    const auto shots = s.shots(extinguishers);
    ASSERT_EQ(shots.size(), 1u);
    // Robot 2 completes the set at step 20 (it hears the others' step-19 holders) and counts
    // from 3; the others hear its count one hop later as 2: all shoot at step 23.
    EXPECT_EQ(**shots.begin(), 23u);
}

TEST_F(Local, SlowHopsAndLostMessagesStillGiveOneStepWhileACopyAtNominalTransitGetsThrough)
{
    // Every hop takes 3 to 6 steps; a third of the messages are lost. Each robot says its count
    // every step, so the least one heard is soon one that took the nominal 3.
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        auto s = swarm(3, 18, 3, 0.33, seed);
        s.run(80);
        const auto shots = s.shots(extinguishers);
        EXPECT_EQ(shots.size(), 1u) << "seed " << seed;
        EXPECT_TRUE(*shots.begin()) << "seed " << seed;
    }
}

TEST_F(Local, AHorizonShorterThanTheSlowHopsSpreadsTheShotsAsTheHopsDo)
{
    // The horizon is what lets slow copies be corrected: with none to spare, the spread shows.
    std::size_t spread = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        auto s = swarm(3, 3, 3, 0.33, seed);
        s.run(80);
        spread += s.shots(extinguishers).size() > 1 ? 1 : 0;
    }
    EXPECT_GT(spread, 0u);
}

TEST_F(Local, AnExtinguisherThatLeavesAfterTheCountdownStartedLeavesTheOthersShootingTogether)
{
    auto s = swarm(1, 10);
    s.run(3); // every holder known at step 1: counting from 10
    s.gone.insert(1);
    s.run(30);
    EXPECT_EQ(s.shots({0, 2, 3}), (std::set<std::optional<Tick>>{11u}));
    EXPECT_FALSE(s.shot[1]);
}

TEST_F(Local, AnExtinguisherThatLeavesBeforeItIsKnownToHoldTheBlockKeepsTheGateShut)
{
    // Without it fewer than R_est can shoot: the fire would stay whatever the others did.
    auto s = swarm(1, 3);
    s.gone.insert(3);
    s.run(50);
    EXPECT_EQ(s.shots(extinguishers), std::set<std::optional<Tick>>{std::nullopt});
}

TEST_F(Local, AMemberThatIsNoExtinguisherLeavingChangesNothing)
{
    auto s = swarm(1, 3);
    s.gone.insert(5);
    s.run(20);
    EXPECT_EQ(s.shots(extinguishers), (std::set<std::optional<Tick>>{4u}));
}

TEST_F(Local, ACountdownForAnotherReadyBlockIsNotHeard)
{
    Trigger t(with(chain::Trigger::local, 1, 1, 3), address(0));
    sync::Countdown other{0, chain::Hash{}, holdings({0, 1, 2, 3}), 0u, address(1)};
    for (int k = 0; k < 10; ++k)
        EXPECT_FALSE(t.step(tree, 0.0, {{1, other}}).shoot) << k;
    auto said = t.step(tree, 0.0, {}).say;
    ASSERT_TRUE(said);
    EXPECT_EQ(said->holders, holdings({0})) << "only itself: nobody heard on its block";
    EXPECT_FALSE(said->steps);
}

TEST_F(Local, ARobotOutsideRSyncTakesNoPartAndAMemberFallsSilentAHorizonAfterItsShot)
{
    Trigger outsider(with(chain::Trigger::local, 1, 1, 3), address(6)); // in R_async, not R_sync
    const auto ready = tree.canonical(ready_number);
    ASSERT_TRUE(ready);
    // Robot 1's count of 1, said a hop ago with every extinguisher's holding: 0 left now.
    const sync::Countdown go{0, *ready, holdings({0, 1, 2, 3}), 1u, address(1)};
    for (int k = 0; k < 5; ++k) {
        const auto out = outsider.step(tree, 0.0, {{1, go}});
        EXPECT_FALSE(out.say) << k;
        EXPECT_FALSE(out.shoot) << k;
    }
    Trigger member(with(chain::Trigger::local, 1, 1, 3), address(0));
    const auto first = member.step(tree, 0.0, {{1, go}});
    EXPECT_EQ(first.countdown, 1u) << "its gate opened now: a count of 0 is more than the slack (2) below its 3, "
                                      "so it is taken only down to 1";
    EXPECT_EQ(first.refused.too_low, 1u);
    const auto second = member.step(tree, 0.0, {{1, {0, *ready, {}, 2u, address(1)}}});
    EXPECT_EQ(second.countdown, 0u) << "2 - 1 is in reach, and its own is lower";
    EXPECT_TRUE(second.shoot);
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(member.step(tree, 0.0, {}).say) << "stragglers may still hear it: " << k;
    const auto late = member.step(tree, 0.0, {});
    EXPECT_TRUE(late.shoot);
    EXPECT_FALSE(late.say) << "a horizon after its shot, nothing left to tell";
}

TEST_F(Local, ACountdownSignedByARobotOutsideRSyncIsRefusedAndOpensNoGate)
{
    Trigger member(with(chain::Trigger::local, 1, 1, 3), address(0));
    const auto ready = tree.canonical(ready_number);
    const sync::Countdown forged{0, *ready, holdings({0, 1, 2, 3}), 0u, address(6)};
    for (int k = 0; k < 5; ++k) {
        const auto out = member.step(tree, 0.0, {{6, forged}});
        EXPECT_FALSE(out.shoot) << k;
        EXPECT_FALSE(out.countdown) << "the outsider's holdings do not count either: " << k;
        EXPECT_EQ(out.refused.outsider, 1u) << k;
    }
}

TEST_F(Local, ASignedLieOfAMemberMovesNoShotBeforeTheGateAndOneHop)
{
    // Robot 4 is in R_sync, no extinguisher, and says 0 from its first countdown on
    // (false_countdown). Without the rule the others took it at once: robots whose gate was
    // still shut shot on hearing it, before every extinguisher held the block. Now every gate
    // opens at step 1 (one hop after the holdings were said) and nobody shoots before step 2.
    auto honest = swarm(1, 6);
    honest.run(30);
    auto lied = swarm(1, 6);
    lied.liars.insert(4);
    lied.run(30);
    const auto shots = lied.shots(extinguishers);
    ASSERT_EQ(shots.size(), 1u) << "the extinguishers still shoot together";
    ASSERT_TRUE(*shots.begin());
    EXPECT_GE(**shots.begin(), 2u) << "not before the gate and one hop";
    EXPECT_LT(**shots.begin(), **honest.shots(extinguishers).begin()) << "the lie moved the shot";
    EXPECT_GT(lied.refused.too_low, 0u) << "the 0 said at the gate is refused";
    EXPECT_EQ(honest.refused.too_low, 0u) << "honest counts are never refused";
}

TEST_F(Local, AnExtinguisherWhoseGateOpensTwoStepsLateTakesTheOthersCount)
{
    // Robot 3 is heard from step 0 but hears nothing before step 3 (a link that came up late):
    // the others open their gates at step 1, robot 3 at step 3, and the count it then hears is
    // two below its own. The geth horizon is 3 steps; with one step of slack it refused that
    // honest count and shot two steps after the others.
    auto s = swarm(1, 3);
    s.deaf_until[3] = 3;
    s.run(40);
    const auto shots = s.shots(extinguishers);
    ASSERT_EQ(shots.size(), 1u) << "one step for all";
    EXPECT_TRUE(*shots.begin());
    EXPECT_EQ(s.refused.too_low, 0u);
}

TEST(TriggerParams, TheHopsComeFromTheNetworkModelAndTheKFromTheContract)
{
    chain::ContractParams c;
    c.trigger = chain::Trigger::chain_paced;
    c.trigger_blocks = 3;
    const auto p = params_for(c, 3, 9);
    EXPECT_EQ(p.kind, chain::Trigger::chain_paced);
    EXPECT_EQ(p.blocks, 3u);
    EXPECT_EQ(p.hop_steps, 3u);
    EXPECT_EQ(p.horizon_steps, 54u) << "six of the slowest hops";
}

} // namespace
} // namespace swarm::trigger
