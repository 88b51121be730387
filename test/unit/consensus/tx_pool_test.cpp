#include "chain_fixture.hpp"
#include "node/chain/tx_pool.hpp"

namespace swarm::chain::test {
namespace {

class Pool : public ::testing::Test, public ChainFixture {
protected:
    ChainState state{genesis.contract};
    TxPool pool;
};

TEST_F(Pool, ExecutableIsNonceOrderedPerSenderFromTheStateNonce)
{
    EXPECT_EQ(pool.add(tx(0, 1), state), std::nullopt);
    EXPECT_EQ(pool.add(tx(0, 0), state), std::nullopt);
    EXPECT_EQ(pool.add(tx(0, 3), state), std::nullopt); // a gap: waits
    const auto out = pool.executable(state, 10);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].nonce, 0u);
    EXPECT_EQ(out[1].nonce, 1u);
}

TEST_F(Pool, DuplicatesAreRefused)
{
    EXPECT_EQ(pool.add(tx(1, 0), state), std::nullopt);
    EXPECT_EQ(pool.add(tx(1, 0), state), PoolError::duplicate);
    EXPECT_EQ(pool.size(), 1u);
}

TEST_F(Pool, StaleNoncesAreRefusedAndIncludedOnesDropped)
{
    ASSERT_EQ(pool.add(tx(1, 0), state), std::nullopt);
    ASSERT_EQ(pool.add(tx(1, 1), state), std::nullopt);
    state.apply(tx(1, 0), 2000, 1);
    pool.on_head_change({}, state);
    EXPECT_FALSE(pool.contains(sealer(1).address(), 0));
    EXPECT_TRUE(pool.contains(sealer(1).address(), 1));
    EXPECT_EQ(pool.add(tx(1, 0), state), PoolError::stale_nonce);
}

TEST_F(Pool, IsBoundedPerSenderAndInTotal)
{
    TxPool small(TxPoolLimits{3, 2});
    EXPECT_EQ(small.add(tx(0, 0), state), std::nullopt);
    EXPECT_EQ(small.add(tx(0, 1), state), std::nullopt);
    EXPECT_EQ(small.add(tx(0, 2), state), PoolError::sender_full);
    EXPECT_EQ(small.add(tx(1, 0), state), std::nullopt);
    EXPECT_EQ(small.add(tx(2, 0), state), PoolError::pool_full);
    EXPECT_EQ(small.size(), 3u);
}

TEST_F(Pool, AbandonedTransactionsComeBack)
{
    const auto t = tx(2, 0);
    pool.on_head_change({t}, state);
    EXPECT_TRUE(pool.contains(sealer(2).address(), 0));
}

} // namespace
} // namespace swarm::chain::test
