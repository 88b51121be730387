#include "test/unit/contract/fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

/// A transaction with no signature: ChainState trusts validated transactions.
Transaction tx(const Address& from, std::uint64_t nonce, Call call)
{
    return Transaction{from, nonce, std::move(call), {}};
}

class ChainStateTest : public ::testing::Test {
protected:
    /// Applies one transaction in its own block after validating it.
    Receipt apply(const Transaction& t)
    {
        EXPECT_EQ(state.validate(t), std::nullopt);
        ++number;
        return state.apply(t, number * 2'000, number);
    }
    /// robot(1) reports the fire, robot(2..7) confirm it: the A-GLBS switch is on.
    void switch_fire(ChainState& s)
    {
        ASSERT_TRUE(s.apply_block({tx(robot(1), s.nonce(robot(1)), ReportFire{fire_location})}, 2'000, 1));
        std::vector<Transaction> txs;
        for (const auto& a : robots(2, 6))
            txs.push_back(tx(a, s.nonce(a), ConfirmFire{0}));
        ASSERT_TRUE(s.apply_block(txs, 4'000, 2));
    }

    ChainState state;
    BlockNumber number = 0;
};

// --- nonces --------------------------------------------------------------------------------

TEST_F(ChainStateTest, NonceIsZeroForAnUnknownSenderAndCountsItsTransactions)
{
    EXPECT_EQ(state.nonce(robot(1)), 0u);
    apply(tx(robot(1), 0, ReportFire{fire_location}));
    EXPECT_EQ(state.nonce(robot(1)), 1u);
    apply(tx(robot(1), 1, ReportFire{far_location}));
    EXPECT_EQ(state.nonce(robot(1)), 2u);
    EXPECT_EQ(state.nonce(robot(2)), 0u);
}

TEST_F(ChainStateTest, ValidateRejectsReplayedAndFutureNonces)
{
    const auto first = tx(robot(1), 0, ReportFire{fire_location});
    EXPECT_EQ(state.validate(tx(robot(1), 1, ConfirmFire{0})), NonceError::nonce_gap);
    apply(first);
    EXPECT_EQ(state.validate(first), NonceError::nonce_too_low);
    EXPECT_EQ(state.validate(tx(robot(1), 2, ConfirmFire{0})), NonceError::nonce_gap);
    EXPECT_EQ(state.validate(tx(robot(1), 1, ConfirmFire{0})), std::nullopt);
    EXPECT_EQ(to_string(NonceError::nonce_too_low), "nonce_too_low");
    EXPECT_EQ(to_string(NonceError::nonce_gap), "nonce_gap");
}

TEST_F(ChainStateTest, ReceiptCarriesTheSenderTheNonceAndTheEvents)
{
    const auto r = apply(tx(robot(1), 0, ReportFire{fire_location}));
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.from, robot(1));
    EXPECT_EQ(r.nonce, 0u);
    ASSERT_EQ(r.events.size(), 2u);
    EXPECT_EQ(std::get<FireReported>(r.events[0]), (FireReported{0, fire_location, robot(1)}));
    EXPECT_TRUE(state.contract().has_confirmed(0, robot(1)));
}

TEST_F(ChainStateTest, ContractGetsTheBlocksNumberAndTimestamp)
{
    ASSERT_TRUE(state.apply(tx(robot(1), 0, ReportFire{fire_location}), 12'345, 6).ok());
    EXPECT_EQ(state.contract().fire(0)->reported, (BlockStamp{6, 12'345}));
}

TEST_F(ChainStateTest, RevertedCallConsumesTheNonceAndLeavesTheContract)
{
    const GlbsContract before = state.contract();
    const auto r = apply(tx(robot(1), 0, ConfirmFire{0}));
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error, CallError::unknown_fire);
    EXPECT_TRUE(r.events.empty());
    EXPECT_EQ(r.nonce, 0u);
    EXPECT_EQ(state.nonce(robot(1)), 1u);
    EXPECT_EQ(state.contract(), before);
}

// --- blocks --------------------------------------------------------------------------------

TEST_F(ChainStateTest, ApplyBlockAppliesInOrderWithConsecutiveNoncesFromOneSender)
{
    const auto receipts =
        state.apply_block({tx(robot(1), 0, ReportFire{fire_location}), tx(robot(2), 0, ConfirmFire{0}),
                           tx(robot(1), 1, ReportFire{far_location})},
                          2'000, 1);
    ASSERT_TRUE(receipts);
    ASSERT_EQ(receipts->size(), 3u);
    EXPECT_TRUE((*receipts)[1].ok()); // the confirmation sees the report of the same block
    EXPECT_EQ((*receipts)[2].nonce, 1u);
    EXPECT_EQ(state.nonce(robot(1)), 2u);
    EXPECT_EQ(state.contract().fire_count(), 2u);
}

TEST_F(ChainStateTest, ApplyBlockIsAllOrNothingOnAValidationFailure)
{
    apply(tx(robot(1), 0, ReportFire{fire_location}));
    const ChainState before = state;

    const auto gap = state.apply_block(
        {tx(robot(2), 0, ConfirmFire{0}), tx(robot(3), 0, ConfirmFire{0}), tx(robot(3), 2, ConfirmFire{0})}, 4'000, 2);
    ASSERT_FALSE(gap);
    EXPECT_EQ(gap.error(), (TxRejection{2, NonceError::nonce_gap}));
    EXPECT_EQ(state, before);
    EXPECT_EQ(state.state_root(), before.state_root());

    // The same transaction twice in one block: the second is a replay.
    const auto twice = state.apply_block({tx(robot(2), 0, ConfirmFire{0}), tx(robot(2), 0, ConfirmFire{0})}, 4'000, 2);
    ASSERT_FALSE(twice);
    EXPECT_EQ(twice.error(), (TxRejection{1, NonceError::nonce_too_low}));
    EXPECT_EQ(state, before);
}

TEST_F(ChainStateTest, RevertedCallsDoNotInvalidateABlock)
{
    // Two robots race for the last place in R_async: both are included, the second reverts.
    ChainState s;
    ASSERT_TRUE(s.apply_block({tx(robot(1), 0, ReportFire{fire_location})}, 2'000, 1));
    std::vector<Transaction> txs;
    for (const auto& a : robots(2, 7))
        txs.push_back(tx(a, 0, ConfirmFire{0}));
    const auto receipts = s.apply_block(txs, 4'000, 2);
    ASSERT_TRUE(receipts);
    EXPECT_TRUE((*receipts)[5].ok());
    EXPECT_EQ((*receipts)[6].error, CallError::switch_already_on);
    EXPECT_EQ(s.nonce(robot(8)), 1u);
    EXPECT_EQ(s.contract().fire(0)->r_async, robots(1, 7));
}

// --- state root ----------------------------------------------------------------------------

TEST_F(ChainStateTest, StateRootIsDeterministic)
{
    ChainState a;
    ChainState b;
    switch_fire(a);
    switch_fire(b);
    EXPECT_EQ(a.state_root(), b.state_root());
    EXPECT_EQ(a.encode(), b.encode());
    EXPECT_EQ(a, b);
}

TEST_F(ChainStateTest, StateRootChangesWithEveryAppliedTransaction)
{
    std::vector<Hash> roots{state.state_root()};
    apply(tx(robot(1), 0, ReportFire{fire_location}));
    roots.push_back(state.state_root());
    apply(tx(robot(2), 0, ConfirmFire{0}));
    roots.push_back(state.state_root());
    apply(tx(robot(2), 1, ConfirmFire{0})); // reverts: only the nonce changes
    roots.push_back(state.state_root());
    apply(tx(robot(3), 0, ConfirmFire{1})); // reverts, for a sender never seen before
    roots.push_back(state.state_root());
    for (std::size_t i = 0; i < roots.size(); ++i)
        for (std::size_t j = i + 1; j < roots.size(); ++j)
            EXPECT_NE(roots[i], roots[j]) << i << " vs " << j;
}

TEST_F(ChainStateTest, StateRootDiffersForADifferentOrderOfConfirmations)
{
    ChainState a;
    ChainState b;
    ASSERT_TRUE(a.apply_block({tx(robot(1), 0, ReportFire{fire_location})}, 2'000, 1));
    ASSERT_TRUE(b.apply_block({tx(robot(1), 0, ReportFire{fire_location})}, 2'000, 1));
    ASSERT_TRUE(a.apply_block({tx(robot(2), 0, ConfirmFire{0}), tx(robot(3), 0, ConfirmFire{0})}, 4'000, 2));
    ASSERT_TRUE(b.apply_block({tx(robot(3), 0, ConfirmFire{0}), tx(robot(2), 0, ConfirmFire{0})}, 4'000, 2));
    EXPECT_NE(a.state_root(), b.state_root());
}

TEST_F(ChainStateTest, StateRootCoversTheBlockStamps)
{
    ChainState a;
    ChainState b;
    ASSERT_TRUE(a.apply_block({tx(robot(1), 0, ReportFire{fire_location})}, 2'000, 1));
    ASSERT_TRUE(b.apply_block({tx(robot(1), 0, ReportFire{fire_location})}, 2'500, 1));
    EXPECT_NE(a.state_root(), b.state_root());
}

TEST_F(ChainStateTest, StateRootCoversTheConsensusParamsButNotTheImposedDelay)
{
    EXPECT_NE(ChainState{}.state_root(), ChainState{ContractParams{.r_est = 5}}.state_root());
    EXPECT_EQ(ChainState{}.state_root(), ChainState{ContractParams{.imposed_delay_ms = 5'000}}.state_root());
}

TEST_F(ChainStateTest, CopiesAreIndependentValues)
{
    switch_fire(state);
    const ChainState fork = state;
    ASSERT_TRUE(state.apply_block({tx(robot(1), 1, ConfirmArrival{0})}, 6'000, 3));
    EXPECT_TRUE(state.contract().has_arrived(0, robot(1)));
    EXPECT_FALSE(fork.contract().has_arrived(0, robot(1)));
    EXPECT_EQ(fork.nonce(robot(1)), 1u);
    EXPECT_NE(fork.state_root(), state.state_root());
}

} // namespace
} // namespace swarm::chain::test
