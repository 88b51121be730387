#include "chain_fixture.hpp"

namespace swarm::chain::test {
namespace {

class Tree : public ::testing::Test, public ChainFixture {
protected:
    BlockTree tree{genesis};
    const Hash g = tree.head_hash();
};

TEST_F(Tree, StartsAtGenesis)
{
    EXPECT_EQ(tree.height(), 0u);
    EXPECT_EQ(tree.total_difficulty(), 0u);
    EXPECT_EQ(tree.size(), 1u);
}

TEST_F(Tree, AValidChildBecomesTheHeadAndReportsTheChange)
{
    const auto b1 = child(tree, g, 1, 2000);
    const auto r = tree.add(b1, 2000);
    ASSERT_EQ(r.status, AddStatus::accepted);
    ASSERT_TRUE(r.head_change);
    EXPECT_FALSE(r.head_change->reorg());
    EXPECT_EQ(r.head_change->new_head, block_hash(b1));
    EXPECT_EQ(tree.height(), 1u);
    EXPECT_EQ(tree.total_difficulty(), 2u);
    EXPECT_EQ(tree.add(b1, 2000).status, AddStatus::duplicate);
}

TEST_F(Tree, BlocksInAnyOrderGiveTheSameHead)
{
    BlockTree builder(genesis);
    std::vector<Block> chain;
    Hash parent = g;
    for (BlockNumber n = 1; n <= 6; ++n) {
        chain.push_back(child(builder, parent, in_turn_for(n), 2000 * n));
        ASSERT_EQ(builder.add(chain.back(), 2000 * n).status, AddStatus::accepted);
        parent = block_hash(chain.back());
    }
    for (auto order : {std::vector<int>{5, 4, 3, 2, 1, 0}, std::vector<int>{2, 0, 5, 1, 4, 3}}) {
        BlockTree t(genesis);
        for (std::size_t k = 0; k < order.size(); ++k) {
            const auto r = t.add(chain[order[k]], 20000);
            EXPECT_TRUE(r.status == AddStatus::accepted || r.status == AddStatus::orphan);
        }
        EXPECT_EQ(t.head_hash(), builder.head_hash());
        EXPECT_EQ(t.orphan_count(), 0u);
    }
}

TEST_F(Tree, AcceptedListsEveryConnectedBlockInConnectionOrderEachAfterItsParent)
{
    BlockTree builder(genesis);
    const auto b1 = child(builder, g, 1, 2000);
    ASSERT_EQ(builder.add(b1, 2000).status, AddStatus::accepted);
    const auto b2 = child(builder, block_hash(b1), 2, 4000);
    const auto side = child(builder, g, 3, 2500); // a side branch: stored too, it may win later
    EXPECT_TRUE(tree.accepted().empty()) << "genesis is built, not accepted";
    ASSERT_EQ(tree.add(b2, 4000).status, AddStatus::orphan);
    EXPECT_TRUE(tree.accepted().empty()) << "an orphan is not in the tree yet";
    ASSERT_EQ(tree.add(b1, 4000).status, AddStatus::accepted);
    ASSERT_EQ(tree.add(side, 4000).status, AddStatus::accepted);
    EXPECT_EQ(tree.accepted(), (std::vector<Hash>{block_hash(b1), block_hash(b2), block_hash(side)}));
    EXPECT_EQ(tree.add(side, 4000).status, AddStatus::duplicate);
    EXPECT_EQ(tree.accepted().size(), 3u);
}

TEST_F(Tree, OrphansAreBoundedOldestFirst)
{
    BlockTree builder(genesis);
    BlockTree small(genesis, BlockTreeLimits{2, 64});
    Hash parent = g;
    std::vector<Block> chain;
    for (BlockNumber n = 1; n <= 4; ++n) {
        chain.push_back(child(builder, parent, in_turn_for(n), 2000 * n));
        ASSERT_EQ(builder.add(chain.back(), 2000 * n).status, AddStatus::accepted);
        parent = block_hash(chain.back());
    }
    for (int k : {1, 2, 3})
        EXPECT_EQ(small.add(chain[k], 10000).status, AddStatus::orphan);
    EXPECT_EQ(small.orphan_count(), 2u);
    ASSERT_EQ(small.add(chain[0], 10000).status, AddStatus::accepted);
    EXPECT_EQ(small.height(), 1u) << "block 2 was evicted, so 3 and 4 cannot connect yet";
}

TEST_F(Tree, FutureBlocksAreHeldUntilTheClockReachesThem)
{
    const auto b1 = child(tree, g, 1, 9000);
    EXPECT_EQ(tree.add(b1, 2000).status, AddStatus::future);
    EXPECT_TRUE(tree.holds(block_hash(b1)));
    EXPECT_TRUE(tree.on_time(8000).empty());
    const auto released = tree.on_time(8500); // within the tolerance
    ASSERT_EQ(released.size(), 1u);
    EXPECT_EQ(released[0].result.status, AddStatus::accepted);
    EXPECT_EQ(released[0].hash, block_hash(b1));
    EXPECT_EQ(tree.head_hash(), block_hash(b1));
}

TEST_F(Tree, ABlockWhoseStateRootLiesIsRejected)
{
    auto b1 = child(tree, g, 1, 2000, {tx(0, 0)});
    b1.header.state_root[0] ^= 1;
    seal(b1, sealer(1));
    const auto r = tree.add(b1, 2000);
    EXPECT_EQ(r.status, AddStatus::invalid);
    ASSERT_TRUE(r.rejection);
    EXPECT_EQ(to_string(*r.rejection), "bad_state_root");
}

TEST_F(Tree, ABlockReplayingANonceIsRejected)
{
    const auto b1 = child(tree, g, 1, 2000, {tx(0, 0)});
    ASSERT_EQ(tree.add(b1, 2000).status, AddStatus::accepted);
    auto b2 = child(tree, block_hash(b1), 2, 4000);
    b2.transactions = {tx(0, 0)};
    b2.header.tx_root = tx_root(b2.transactions);
    seal(b2, sealer(2));
    const auto r = tree.add(b2, 4000);
    EXPECT_EQ(r.status, AddStatus::invalid);
    EXPECT_EQ(to_string(*r.rejection), "nonce_too_low");
}

TEST_F(Tree, ABadSealIsRejectedBeforeAnythingIsHeld)
{
    auto b1 = child(tree, g, 1, 2000);
    b1.header.parent[0] ^= 1; // unknown parent, and the seal no longer matches
    const auto r = tree.add(b1, 2000);
    EXPECT_EQ(r.status, AddStatus::invalid);
    EXPECT_EQ(to_string(*r.rejection), "bad_seal");
    EXPECT_EQ(tree.orphan_count(), 0u);
}

TEST_F(Tree, ABreachOfCliqueIsRejectedWithItsReason)
{
    const auto b1 = child(tree, g, 1, 2000);
    ASSERT_EQ(tree.add(b1, 2000).status, AddStatus::accepted);
    const auto again = child(tree, block_hash(b1), 1, 4000);
    const auto r = tree.add(again, 4000);
    EXPECT_EQ(r.status, AddStatus::invalid);
    EXPECT_EQ(to_string(*r.rejection), "recently_signed");
}

TEST_F(Tree, HigherTotalDifficultyWins)
{
    const auto out = child(tree, g, 3, 2500); // out of turn: difficulty 1
    ASSERT_EQ(tree.add(out, 2500).status, AddStatus::accepted);
    EXPECT_EQ(tree.head_hash(), block_hash(out));
    const auto in = child(tree, g, 1, 2000); // in turn: difficulty 2
    const auto r = tree.add(in, 2500);
    ASSERT_TRUE(r.head_change);
    EXPECT_TRUE(r.head_change->reorg());
    EXPECT_EQ(tree.head_hash(), block_hash(in));
}

TEST_F(Tree, OnEqualDifficultyTheLowerHeightWins)
{
    // Two out-of-turn blocks (1 + 1) against one in-turn block (2).
    const auto a1 = child(tree, g, 3, 2500);
    ASSERT_EQ(tree.add(a1, 2500).status, AddStatus::accepted);
    const auto a2 = child(tree, block_hash(a1), 4, 4600); // block 2 is in turn for sealer 2
    ASSERT_EQ(tree.add(a2, 4600).status, AddStatus::accepted);
    ASSERT_EQ(tree.height(), 2u);
    ASSERT_EQ(tree.total_difficulty(), 2u);
    const auto b1 = child(tree, g, 1, 2000);
    ASSERT_EQ(tree.add(b1, 4600).status, AddStatus::accepted);
    EXPECT_EQ(tree.head_hash(), block_hash(b1));
}

TEST_F(Tree, OnEqualDifficultyAndHeightTheLowerHashWins)
{
    const auto x = child(tree, g, 3, 2500);
    const auto y = child(tree, g, 4, 2500);
    const auto low = std::min(block_hash(x), block_hash(y));
    for (const auto& order : {std::vector<Block>{x, y}, std::vector<Block>{y, x}}) {
        BlockTree t(genesis);
        for (const auto& b : order)
            ASSERT_EQ(t.add(b, 2500).status, AddStatus::accepted);
        EXPECT_EQ(t.head_hash(), low);
    }
}

TEST_F(Tree, AReorgReturnsTheAbandonedTransactions)
{
    const auto t0 = tx(0, 0);
    const auto side = child(tree, g, 3, 2500, {t0});
    ASSERT_EQ(tree.add(side, 2500).status, AddStatus::accepted);
    const auto main = child(tree, g, 1, 2000);
    const auto r = tree.add(main, 2600);
    ASSERT_TRUE(r.head_change);
    ASSERT_EQ(r.head_change->abandoned.size(), 1u);
    EXPECT_EQ(r.head_change->abandoned[0], t0);
    EXPECT_EQ(r.head_change->common_ancestor, g);
}

TEST_F(Tree, RecentSealersAreNewestFirstAndBounded)
{
    Hash parent = g;
    for (BlockNumber n = 1; n <= 4; ++n) {
        const auto b = child(tree, parent, in_turn_for(n), 2000 * n);
        ASSERT_EQ(tree.add(b, 2000 * n).status, AddStatus::accepted);
        parent = block_hash(b);
    }
    const auto recent = tree.recent_sealers(tree.head_hash());
    ASSERT_EQ(recent.size(), 2u); // signer_limit(5) − 1
    EXPECT_EQ(recent[0], sealer(4).address());
    EXPECT_EQ(recent[1], sealer(3).address());
}

} // namespace
} // namespace swarm::chain::test
