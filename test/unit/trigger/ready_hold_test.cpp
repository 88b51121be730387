// The ready state an extinguisher waits on through reorgs (glbs.ready_on: state;
// node/trigger/ready_hold.hpp), against the paper's ready block, on chains built block by block:
// each "fork" is a tree of its own, and stepping a trigger with another tree is the reorg.
#include "../consensus/chain_fixture.hpp"
#include "node/trigger/trigger.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarm::trigger {
namespace {

using chain::BlockTree;

// Seven sealers in turn (|R_async| 7, |R_sync| 6, R_est 4). Block 1 switches the A-GLBS; the
// arrivals come in a block of their own, ready at 2 s × its number.
class Hold : public ::testing::Test {
protected:
    Hold() { fixture.genesis.contract.ready_on = chain::ReadyOn::state; }

    /// The next block, in turn, at 2 s × its number (+ `late_ms`, then by sealer `sealer`).
    chain::Hash seal_next(BlockTree& t, std::vector<chain::Transaction> txs = {}, chain::TimestampMs late_ms = 0,
                          std::size_t sealer = 6)
    {
        const chain::BlockNumber n = t.height() + 1;
        const auto who = late_ms == 0 ? fixture.in_turn_for(n) : sealer;
        const auto block = fixture.child(t, t.head_hash(), who, n * period_ms + late_ms, std::move(txs));
        EXPECT_EQ(t.add(block, n * period_ms + late_ms).status, chain::AddStatus::accepted);
        return chain::block_hash(block);
    }
    BlockTree switched()
    {
        BlockTree t{fixture.genesis};
        std::vector<chain::Transaction> reports{fixture.tx(0, 0, chain::ReportFire{chain::Location{100, 200}})};
        for (std::size_t i = 1; i < 7; ++i)
            reports.push_back(fixture.tx(i, 0, chain::ConfirmFire{0}));
        seal_next(t, reports);
        return t;
    }
    /// Arrivals of `robots`, in that order, in the next block.
    void arrive(BlockTree& t, const std::vector<std::size_t>& robots, chain::TimestampMs late_ms = 0)
    {
        std::vector<chain::Transaction> txs;
        for (const auto r : robots)
            txs.push_back(fixture.tx(r, 1, chain::ConfirmArrival{0}));
        seal_next(t, txs, late_ms);
    }
    Trigger paper(chain::ReadyOn on, std::size_t robot) const
    {
        Params p;
        p.ready_on = on;
        p.imposed_delay_ms = delay_ms;
        p.period_ms = period_ms;
        return Trigger(p, fixture.sealer(robot).address());
    }
    /// The lowest four addresses of sealers 0-5: the extinguishers under ready_on: state.
    std::vector<std::size_t> lowest_four(std::vector<std::size_t> robots) const
    {
        std::sort(robots.begin(), robots.end(),
                  [&](auto a, auto b) { return fixture.sealer(a).address() < fixture.sealer(b).address(); });
        robots.resize(4);
        return robots;
    }

    static constexpr chain::TimestampMs period_ms = 2000;
    static constexpr chain::TimestampMs delay_ms = 10'000;
    chain::test::ChainFixture fixture{7};
};

double seconds(chain::TimestampMs ms) { return static_cast<double>(ms) / 1000.0; }

TEST_F(Hold, TheSameArrivalsInAnotherOrderAreTheSameStateAndTheLowestAddressesShoot)
{
    BlockTree a = switched(), b = switched();
    arrive(a, {0, 1, 2, 3, 4, 5});
    arrive(b, {5, 4, 3, 2, 1, 0});
    const auto sa = ready_state_of(a.head_state()), sb = ready_state_of(b.head_state());
    ASSERT_TRUE(sa && sb);
    EXPECT_EQ(*sa, *sb);
    EXPECT_EQ(digest(*sa), digest(*sb));
    const auto fire = a.head_state().contract().fire(0);
    for (const auto r : lowest_four({0, 1, 2, 3, 4, 5}))
        EXPECT_TRUE(a.head_state().contract().is_extinguisher(0, fixture.sealer(r).address())) << r;
    EXPECT_EQ(fire->extinguishers, b.head_state().contract().fire(0)->extinguishers);
}

TEST_F(Hold, AReorgOntoAnotherBlockOfTheSameStateKeepsTheWaitAndItsStart)
{
    // The minority's ready block is block 2 (4 s); the majority's chain carries the same
    // arrivals a block later (6 s), in another order.
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {3, 1, 5, 0, 2, 4});
    const auto robot = lowest_four({0, 1, 2, 3, 4, 5}).front();
    const double at_minority = seconds(2 * period_ms + delay_ms);

    auto state = paper(chain::ReadyOn::state, robot);
    EXPECT_FALSE(state.step(minority, at_minority - 0.1, {}).shoot);
    EXPECT_TRUE(state.step(majority, at_minority, {}).shoot) << "timed from the minority's block, which it saw first";
    EXPECT_EQ(state.held()->since_ms, 2 * period_ms);

    // Nor does a block of the state more than a period earlier move a wait that started later:
    // a timer moved back would fire at once, at the tick of each robot's own reorg.
    BlockTree latest = switched();
    seal_next(latest);
    seal_next(latest);
    arrive(latest, {0, 1, 2, 3, 4, 5}); // block 4, 8 s
    auto later_first = paper(chain::ReadyOn::state, robot);
    EXPECT_FALSE(later_first.step(latest, 0.0, {}).shoot);
    EXPECT_FALSE(later_first.step(minority, at_minority, {}).shoot);
    EXPECT_EQ(later_first.held()->since_ms, 4 * period_ms);

    auto block = paper(chain::ReadyOn::block, robot);
    EXPECT_FALSE(block.step(minority, at_minority - 0.1, {}).shoot);
    EXPECT_FALSE(block.step(majority, at_minority, {}).shoot) << "the paper's wait starts over from 6 s";
    EXPECT_TRUE(block.step(majority, seconds(3 * period_ms + delay_ms), {}).shoot);
}

TEST_F(Hold, ASiblingOfTheSameStateSealedWithinAPeriodTimesEveryRobotsWaitAlike)
{
    // Two blocks at height 2 with the same arrivals, 4.0 s in turn and 4.5 s out of turn: a robot
    // that saw the later sibling first moves its wait to the earlier one, as fork choice does,
    // when it comes within a period.
    BlockTree in_turn = switched(), out_of_turn = switched();
    arrive(in_turn, {0, 1, 2, 3, 4, 5});
    arrive(out_of_turn, {0, 1, 2, 3, 4, 5}, 500);
    const auto robot = lowest_four({0, 1, 2, 3, 4, 5}).front();
    auto saw_late = paper(chain::ReadyOn::state, robot);
    saw_late.step(out_of_turn, 0.0, {});
    EXPECT_EQ(saw_late.held()->since_ms, 2 * period_ms + 500);
    saw_late.step(in_turn, 0.0, {});
    EXPECT_EQ(saw_late.held()->since_ms, 2 * period_ms);
    saw_late.step(out_of_turn, 0.0, {});
    EXPECT_EQ(saw_late.held()->since_ms, 2 * period_ms) << "never moved later";
    // The earlier sibling more than a period after the robot first held the state: mid-wait.
    auto heard_late = paper(chain::ReadyOn::state, robot);
    heard_late.step(out_of_turn, 10.0, {});
    heard_late.step(in_turn, 12.1, {});
    EXPECT_EQ(heard_late.held()->since_ms, 2 * period_ms + 500);
}

TEST_F(Hold, AHeadThatIsNotReadyButContradictsNothingKeepsTheState)
{
    // The majority's chain has switched but holds no arrival yet: they wait in its pools.
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {0, 1}); // two of the state's arrivals: still nothing against it
    const auto robot = lowest_four({0, 1, 2, 3, 4, 5}).front();
    const double trigger_s = seconds(2 * period_ms + delay_ms);

    auto state = paper(chain::ReadyOn::state, robot);
    state.step(minority, 0.0, {});
    EXPECT_TRUE(state.step(majority, trigger_s, {}).shoot);
    ASSERT_TRUE(state.held());
    EXPECT_FALSE(state.held()->number) << "the held state's block is not on this head";

    auto block = paper(chain::ReadyOn::block, robot);
    block.step(minority, 0.0, {});
    EXPECT_FALSE(block.step(majority, trigger_s, {}).shoot) << "the paper's robot stopped waiting";
}

TEST_F(Hold, AHeadThatContradictsTheStateLetsItGo)
{
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {6}); // robot 6 arrived on the majority's chain: its R_sync cannot be the state's
    auto t = paper(chain::ReadyOn::state, lowest_four({0, 1, 2, 3, 4, 5}).front());
    t.step(minority, 0.0, {});
    EXPECT_FALSE(t.step(majority, 1e6, {}).shoot);
    EXPECT_FALSE(t.held());
    EXPECT_TRUE(ReadyHold::contradicts(majority.head_state(), *ready_state_of(minority.head_state())));
    EXPECT_FALSE(ReadyHold::contradicts(switched().head_state(), *ready_state_of(minority.head_state())));
}

TEST_F(Hold, AReorgOntoAnotherStateIsFollowedAndTimedFromItsOwnBlock)
{
    BlockTree first = switched(), second = switched();
    arrive(first, {0, 1, 2, 3, 4, 5});
    seal_next(second);
    arrive(second, {1, 2, 3, 4, 5, 6}); // robot 6 instead of robot 0
    const auto before = ready_state_of(first.head_state()), after = ready_state_of(second.head_state());
    ASSERT_NE(*before, *after);
    // A robot that shoots in both states waits from the second block once its head moved there.
    std::size_t both = 99;
    for (const auto r : lowest_four({1, 2, 3, 4, 5, 6}))
        for (const auto q : lowest_four({0, 1, 2, 3, 4, 5}))
            both = r == q && both == 99 ? r : both;
    ASSERT_NE(both, 99u);
    auto t = paper(chain::ReadyOn::state, both);
    EXPECT_FALSE(t.step(first, 0.0, {}).shoot);
    EXPECT_FALSE(t.step(second, seconds(2 * period_ms + delay_ms), {}).shoot);
    EXPECT_EQ(t.held()->digest, digest(*after));
    EXPECT_EQ(t.held()->since_ms, 3 * period_ms);
    EXPECT_TRUE(t.step(second, seconds(3 * period_ms + delay_ms), {}).shoot);
}

TEST_F(Hold, TheLocalCountdownKeepsCountingThroughAReorgThatKeepsTheState)
{
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {5, 4, 3, 2, 1, 0});
    Params p;
    p.kind = chain::Trigger::local;
    p.ready_on = chain::ReadyOn::state;
    p.horizon_steps = 3;
    const auto shooters = lowest_four({0, 1, 2, 3, 4, 5});
    Trigger t(p, fixture.sealer(shooters[0]).address());
    // The others say they hold the state: the gate opens at once, the count starts at 3.
    sync::Countdown others{
        0, digest(*ready_state_of(minority.head_state())), {}, std::nullopt, fixture.sealer(shooters[1]).address()};
    for (const auto r : shooters)
        others.holders.push_back({fixture.sealer(r).address(), {}});
    const std::vector<std::pair<RobotId, sync::Countdown>> heard{{1, others}};
    EXPECT_EQ(t.step(minority, 0.0, heard).countdown, 3u);
    EXPECT_EQ(t.step(majority, 0.0, {}).countdown, 2u) << "not started over by the other block";
    EXPECT_EQ(t.step(majority, 0.0, {}).countdown, 1u);
    EXPECT_TRUE(t.step(majority, 0.0, {}).shoot);
}

} // namespace
} // namespace swarm::trigger
