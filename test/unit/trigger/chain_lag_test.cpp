// What a robot proposes under glbs.imposed_delay: auto (issue 27; node/trigger/chain_lag.hpp),
// and that the robots at the fire shoot at R_sync's one chosen Δt on every fork that carries the
// same arrivals, on chains built block by block.
#include "../consensus/chain_fixture.hpp"
#include "node/trigger/chain_lag.hpp"
#include "node/trigger/trigger.hpp"

#include <gtest/gtest.h>

namespace swarm::trigger {
namespace {

using chain::BlockTree;

constexpr chain::TimestampMs period_ms = 2000;

class Lag : public ::testing::Test {
protected:
    /// Sealer `who`'s block on `parent`, stamped `stamp_ms`, received at `now_ms`.
    chain::Hash add(BlockTree& t, const chain::Hash& parent, std::size_t who, chain::TimestampMs stamp_ms,
                    chain::TimestampMs now_ms, std::vector<chain::Transaction> txs = {})
    {
        const auto block = fixture.child(t, parent, who, stamp_ms, std::move(txs));
        EXPECT_EQ(t.add(block, now_ms).status, chain::AddStatus::accepted);
        return chain::block_hash(block);
    }
    /// The next block in turn, stamped n × 2 s, received `late_ms` after its stamp.
    chain::Hash next(BlockTree& t, chain::TimestampMs late_ms = 0)
    {
        const chain::BlockNumber n = t.height() + 1;
        return add(t, t.head_hash(), fixture.in_turn_for(n), n * period_ms, n * period_ms + late_ms);
    }
    chain::test::ChainFixture fixture{7};
};

TEST_F(Lag, BlocksHeldAsTheyAreSealedProposeOneBlockPeriod)
{
    BlockTree t{fixture.genesis};
    ChainLag lag({.window = 32, .period_ms = period_ms});
    lag.step(t, 0);
    EXPECT_EQ(lag.lag_ms(), 0u) << "before the first block";
    for (int i = 0; i < 5; ++i) {
        next(t);
        lag.step(t, t.head().header.timestamp);
    }
    EXPECT_EQ(lag.lag_ms(), 0u);
    EXPECT_EQ(lag.proposal_ms(), period_ms);
}

TEST_F(Lag, ABlockThatCameLateProposesThePeriodAndTwiceItsLateness)
{
    BlockTree t{fixture.genesis};
    ChainLag lag({.window = 32, .period_ms = period_ms});
    next(t);
    lag.step(t, 2000);
    next(t, 1500);
    lag.step(t, 4000 + 1500);
    next(t, 300);
    lag.step(t, 6000 + 300);
    EXPECT_EQ(lag.lag_ms(), 1500u) << "the largest over the window";
    EXPECT_EQ(lag.proposal_ms(), period_ms + 2 * 1500);
    // Stepping again without a new block measures nothing new.
    lag.step(t, 60'000);
    EXPECT_EQ(lag.lag_ms(), 1500u);
}

TEST_F(Lag, AReorgCountsFromEachNewBlocksStampToWhenItCame)
{
    BlockTree t{fixture.genesis};
    ChainLag lag({.window = 32, .period_ms = period_ms});
    const auto genesis = t.head_hash();
    next(t);
    lag.step(t, 2000);
    // Another group's chain, heavier (an out-of-turn block, then an in-turn one), met at 9 s.
    const auto fork1 = add(t, genesis, 3, 2500, 9000);
    add(t, fork1, fixture.in_turn_for(2), 4500, 9000);
    ASSERT_EQ(t.height(), 2u);
    ASSERT_EQ(t.canonical(1), fork1);
    lag.step(t, 9000);
    EXPECT_EQ(lag.lag_ms(), 9000u - 2500u);
}

TEST_F(Lag, TheWindowForgetsOldHeights)
{
    BlockTree t{fixture.genesis};
    ChainLag lag({.window = 2, .period_ms = period_ms});
    next(t, 5000);
    lag.step(t, 2000 + 5000);
    EXPECT_EQ(lag.lag_ms(), 5000u);
    next(t);
    lag.step(t, 4000 + 5000 - 3000); // block 2 is at 4 s; the clock reads 6 s
    next(t);
    lag.step(t, 6000);
    EXPECT_EQ(lag.lag_ms(), 2000u) << "height 1 is out of the window; block 2 came at 6 s";
    next(t);
    lag.step(t, 8000);
    EXPECT_EQ(lag.lag_ms(), 0u);
}

TEST_F(Lag, ARestoredChainCountsAsOnTimeAndWhatComesAfterIsMeasured)
{
    BlockTree t{fixture.genesis};
    for (int i = 0; i < 3; ++i)
        next(t);
    ChainLag lag({.window = 32, .period_ms = period_ms});
    lag.restore(t); // reloaded at 60 s: when it got blocks 1-3 is lost with the process
    lag.step(t, 60'000);
    EXPECT_EQ(lag.lag_ms(), 0u);
    next(t, 700);
    lag.step(t, 8000 + 700);
    EXPECT_EQ(lag.lag_ms(), 700u);
}

// Seven sealers (|R_async| 7, |R_sync| 6, R_est 4) under imposed_delay: auto. The arrivals of
// robots 0-5 say 3 s + r × 0.1 s and propose 4-9 s: R_sync chooses 7 s, the upper median.
class Chosen : public Lag {
protected:
    Chosen()
    {
        fixture.genesis.contract.ready_on = chain::ReadyOn::state;
        fixture.genesis.contract.auto_delay = chain::DelayBounds{2000, 120'000};
    }
    BlockTree switched()
    {
        BlockTree t{fixture.genesis};
        std::vector<chain::Transaction> reports{fixture.tx(0, 0, chain::ReportFire{chain::Location{100, 200}})};
        for (std::size_t i = 1; i < 7; ++i)
            reports.push_back(fixture.tx(i, 0, chain::ConfirmFire{0}));
        add(t, t.head_hash(), fixture.in_turn_for(1), period_ms, period_ms, reports);
        return t;
    }
    void arrive(BlockTree& t, const std::vector<std::size_t>& robots, chain::TimestampMs stamp_ms)
    {
        std::vector<chain::Transaction> txs;
        for (const auto r : robots) {
            chain::ConfirmArrival a{0, {}, 3000 + 100 * r};
            a.delay_ms = 4000 + 1000 * r;
            txs.push_back(fixture.tx(r, 1, a));
        }
        add(t, t.head_hash(), fixture.in_turn_for(t.height() + 1), stamp_ms, stamp_ms, txs);
    }
    Trigger paper(std::size_t robot) const
    {
        Params p;
        p.ready_on = chain::ReadyOn::state;
        p.imposed_delay_ms = 30'000; // the genesis's, unused under auto
        p.period_ms = period_ms;
        return Trigger(p, fixture.sealer(robot).address());
    }
};

TEST_F(Chosen, EveryForkWithTheSameArrivalsCarriesTheSameDelayAndTheRobotsShootAtIt)
{
    BlockTree a = switched(), b = switched();
    arrive(a, {0, 1, 2, 3, 4, 5}, 4000);
    arrive(b, {5, 4, 3, 2, 1, 0}, 4000);
    const auto sa = ready_state_of(a.head_state()), sb = ready_state_of(b.head_state());
    ASSERT_TRUE(sa && sb);
    EXPECT_EQ(sa->delay_ms, 7000u);
    EXPECT_EQ(*sa, *sb);
    EXPECT_EQ(digest(*sa), digest(*sb));
    // R_sync's last arrival said 3.5 s: every extinguisher shoots at 3.5 s + 7 s, on either fork.
    for (const auto& [tree, robot] : {std::pair{&a, std::size_t{0}}, std::pair{&b, std::size_t{5}}}) {
        auto trigger = paper(robot);
        EXPECT_FALSE(trigger.step(*tree, 10.4, {}).shoot);
        EXPECT_TRUE(trigger.step(*tree, 10.5, {}).shoot);
    }
}

TEST_F(Chosen, OtherProposalsAreAnotherState)
{
    BlockTree a = switched(), b = switched();
    arrive(a, {0, 1, 2, 3, 4, 5}, 4000);
    std::vector<chain::Transaction> txs;
    for (const std::size_t r : {0, 1, 2, 3, 4, 5}) {
        chain::ConfirmArrival arrival{0, {}, 3000 + 100 * r};
        arrival.delay_ms = 50'000;
        txs.push_back(fixture.tx(r, 1, arrival));
    }
    add(b, b.head_hash(), fixture.in_turn_for(2), 4000, 4000, txs);
    const auto sa = ready_state_of(a.head_state()), sb = ready_state_of(b.head_state());
    ASSERT_TRUE(sa && sb);
    EXPECT_EQ(sb->delay_ms, 50'000u);
    EXPECT_NE(digest(*sa), digest(*sb));
}

} // namespace
} // namespace swarm::trigger
