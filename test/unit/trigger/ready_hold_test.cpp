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
// arrivals come in a block of their own, at 2 s × its number; robot r arrived at 3 s + r × 0.1 s
// (robot 6 at 5 s), as its arrival says.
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
    static chain::TimestampMs arrived_ms(std::size_t robot) { return robot == 6 ? 5000 : 3000 + 100 * robot; }
    void arrive(BlockTree& t, const std::vector<std::size_t>& robots, chain::TimestampMs late_ms = 0)
    {
        std::vector<chain::Transaction> txs;
        for (const auto r : robots)
            txs.push_back(fixture.tx(r, 1, chain::ConfirmArrival{0, {}, arrived_ms(r)}));
        seal_next(t, txs, late_ms);
    }
    Trigger paper(chain::ReadyOn on, std::size_t robot, chain::TimestampMs delay = delay_ms) const
    {
        Params p;
        p.ready_on = on;
        p.imposed_delay_ms = delay;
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

TEST_F(Hold, AReorgOntoAnotherBlockOfTheSameStateKeepsTheWaitTimedFromTheArrivals)
{
    // The minority's ready block is block 2 (4 s); the majority's chain carries the same
    // arrivals a block later (6 s), in another order. The state's wait starts at the last
    // arrival, 3.5 s, on both: whichever block a robot saw first, and whenever it moves.
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {3, 1, 5, 0, 2, 4});
    EXPECT_EQ(ready_state_of(minority.head_state())->since_ms, arrived_ms(5));
    EXPECT_EQ(ready_state_of(minority.head_state()), ready_state_of(majority.head_state()));
    const auto robot = lowest_four({0, 1, 2, 3, 4, 5}).front();
    const double trigger_s = seconds(arrived_ms(5) + delay_ms);
    for (const auto* first : {&minority, &majority}) {
        auto state = paper(chain::ReadyOn::state, robot);
        EXPECT_FALSE(state.step(*first, trigger_s - 0.1, {}).shoot);
        EXPECT_TRUE(state.step(first == &minority ? majority : minority, trigger_s, {}).shoot);
    }
    auto block = paper(chain::ReadyOn::block, robot);
    EXPECT_FALSE(block.step(minority, seconds(2 * period_ms + delay_ms) - 0.1, {}).shoot);
    EXPECT_FALSE(block.step(majority, seconds(2 * period_ms + delay_ms), {}).shoot) << "the paper's starts over at 6 s";
    EXPECT_TRUE(block.step(majority, seconds(3 * period_ms + delay_ms), {}).shoot);
}

TEST_F(Hold, AGroupThatStalledLongerThanTheDelayWaitsABlockPeriodFromTheBlockThatBroughtTheState)
{
    // The arrivals (the last at 3.5 s) are sealed only at 24 s, when the group met the majority:
    // 3.5 s + Δt has long passed. Shooting at once would split the group by the block's spread;
    // each waits one block period from the block instead, and shoots with the others at 26 s.
    BlockTree t = switched();
    arrive(t, {0, 1, 2, 3, 4, 5}, 20'000);
    const auto robots = lowest_four({0, 1, 2, 3, 4, 5});
    auto early = paper(chain::ReadyOn::state, robots[0]), late = paper(chain::ReadyOn::state, robots[1]);
    EXPECT_FALSE(early.step(t, 24.1, {}).shoot) << "the first to learn";
    EXPECT_FALSE(late.step(t, 25.9, {}).shoot) << "a hop and more later";
    EXPECT_TRUE(early.step(t, 26.0, {}).shoot);
    EXPECT_TRUE(late.step(t, 26.0, {}).shoot);
}

TEST_F(Hold, TheBlockThatBroughtTheStateStaysItsBlockThroughAReorgThatKeepsTheState)
{
    // Δt 2 s: the minority's block (4 s) brings the state; the majority's (6 s) replaces it. The
    // shot stays at 4 s + min(Δt, period) = 6 s, not 8 s from the block the head has now.
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {3, 1, 5, 0, 2, 4});
    auto robot = paper(chain::ReadyOn::state, lowest_four({0, 1, 2, 3, 4, 5}).front(), 2000);
    EXPECT_FALSE(robot.step(minority, 5.9, {}).shoot);
    EXPECT_EQ(robot.held()->block_ms, 2 * period_ms);
    EXPECT_TRUE(robot.step(majority, 6.0, {}).shoot);
    EXPECT_EQ(robot.held()->block_ms, 2 * period_ms);
}

TEST(TriggerMs, ALongerDelayNeverShootsEarlierNeverLaterThanThePapersAndForkFreeOnceLongEnough)
{
    const std::uint64_t period = 2000;
    for (std::uint64_t since = 0; since <= 4000; since += 500)
        for (std::uint64_t block = since; block <= since + 40'000; block += 700)
            for (std::uint64_t delay = 0; delay <= 40'000; delay += 100) {
                const auto t = trigger_ms(since, block, delay, period);
                EXPECT_LE(trigger_ms(since, block, delay, period), trigger_ms(since, block, delay + 100, period));
                EXPECT_LE(t, block + delay) << "the paper's";
                EXPECT_GE(t, since + delay);
                EXPECT_GE(t, block + std::min(delay, period));
                if (delay >= block - since + period) {
                    EXPECT_EQ(t, since + delay) << "every fork's block this early gives the same time";
                }
            }
}

TEST_F(Hold, SiblingBlocksOfOneStateAtOtherTimesGiveOneTime)
{
    // Two blocks at height 2 with the same arrivals, 4.0 s in turn and 4.5 s out of turn.
    BlockTree in_turn = switched(), out_of_turn = switched();
    arrive(in_turn, {0, 1, 2, 3, 4, 5});
    arrive(out_of_turn, {0, 1, 2, 3, 4, 5}, 500);
    ASSERT_NE(in_turn.head_hash(), out_of_turn.head_hash());
    EXPECT_EQ(ready_state_of(in_turn.head_state()), ready_state_of(out_of_turn.head_state()));
}

TEST_F(Hold, UnderReadyOnStateAnArrivalWithoutItsTimeOrFromTheFutureReverts)
{
    BlockTree t = switched();
    std::vector<chain::Transaction> txs{fixture.tx(0, 1, chain::ConfirmArrival{0}),
                                        fixture.tx(1, 1, chain::ConfirmArrival{0, {}, 2 * period_ms + 1})};
    for (std::size_t r = 2; r < 6; ++r)
        txs.push_back(fixture.tx(r, 1, chain::ConfirmArrival{0, {}, arrived_ms(r)}));
    seal_next(t, txs); // block 2, 4 s
    const auto fire = t.head_state().contract().fire(0);
    EXPECT_EQ(fire->arrivals.size(), 4u) << "robot 0 said no time, robot 1 one after its block";
    EXPECT_FALSE(fire->sync_ready());
}

TEST_F(Hold, AHeadThatIsNotReadyButContradictsNothingKeepsTheState)
{
    // The majority's chain has switched but holds no arrival yet: they wait in its pools.
    BlockTree minority = switched(), majority = switched();
    arrive(minority, {0, 1, 2, 3, 4, 5});
    seal_next(majority);
    arrive(majority, {0, 1}); // two of the state's arrivals: still nothing against it
    const auto robot = lowest_four({0, 1, 2, 3, 4, 5}).front();
    const double trigger_s = seconds(2 * period_ms + delay_ms); // the paper's; the state's is earlier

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

TEST_F(Hold, AReorgOntoAnotherStateIsFollowedAndTimedFromItsOwnArrivals)
{
    BlockTree first = switched(), second = switched();
    arrive(first, {0, 1, 2, 3, 4, 5});
    seal_next(second);
    arrive(second, {1, 2, 3, 4, 5, 6}); // robot 6 (at 5 s) instead of robot 0
    const auto before = ready_state_of(first.head_state()), after = ready_state_of(second.head_state());
    ASSERT_NE(*before, *after);
    // A robot that shoots in both states waits from robot 6's arrival once its head moved there.
    std::size_t both = 99;
    for (const auto r : lowest_four({1, 2, 3, 4, 5, 6}))
        for (const auto q : lowest_four({0, 1, 2, 3, 4, 5}))
            both = r == q && both == 99 ? r : both;
    ASSERT_NE(both, 99u);
    auto t = paper(chain::ReadyOn::state, both);
    EXPECT_FALSE(t.step(first, 0.0, {}).shoot);
    EXPECT_FALSE(t.step(second, seconds(arrived_ms(5) + delay_ms), {}).shoot);
    EXPECT_EQ(t.held()->digest, digest(*after));
    EXPECT_EQ(t.held()->state.since_ms, arrived_ms(6));
    EXPECT_TRUE(t.step(second, seconds(arrived_ms(6) + delay_ms), {}).shoot);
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
