#include "chain_fixture.hpp"

#include <cstdint>
#include <limits>

namespace swarm::chain::test {
namespace {

class Clique : public ::testing::Test, public ChainFixture {
protected:
    BlockTree tree{genesis};
    const Hash g = tree.head_hash();
    BlockHeader header_by(std::size_t i, BlockNumber n, TimestampMs t)
    {
        BlockHeader h;
        h.number = n;
        h.timestamp = t;
        h.sealer = sealer(i).address();
        h.difficulty = in_turn_for(n) == i ? difficulty_in_turn : difficulty_out_of_turn;
        return h;
    }
};

TEST_F(Clique, AnInTurnBlockOnePeriodAfterItsParentIsValid)
{
    EXPECT_EQ(validate_clique(genesis, header_by(1, 1, 2000), tree.head().header, {}), std::nullopt);
}

TEST_F(Clique, NumberMustFollowTheParent)
{
    EXPECT_EQ(validate_clique(genesis, header_by(2, 2, 2000), tree.head().header, {}), CliqueError::wrong_number);
}

TEST_F(Clique, TimestampMustBeAtLeastOnePeriodAfterTheParent)
{
    EXPECT_EQ(validate_clique(genesis, header_by(1, 1, 1999), tree.head().header, {}),
              CliqueError::timestamp_too_early);
}

// test/fuzz/corpus/chain_rules/regression-*: parent.number + 1 and parent.timestamp + period
// wrapped around at the top of their range.
TEST_F(Clique, NumberAndTimestampRulesDoNotWrapAroundAtTheTopOfTheRange)
{
    constexpr auto top = std::numeric_limits<std::uint64_t>::max();
    BlockHeader parent = header_by(1, top, 1000);
    EXPECT_EQ(validate_clique(genesis, header_by(1, 0, 4000), parent, {}), CliqueError::wrong_number);
    parent = header_by(1, 1, top - 1000);
    // top - 1000 + 2000 wraps to 999: a stamp of 5000 is before its parent, not a period after it.
    EXPECT_EQ(validate_clique(genesis, header_by(2, 2, 5000), parent, {}), CliqueError::timestamp_too_early);
    EXPECT_EQ(validate_clique(genesis, header_by(2, 2, top), parent, {}), CliqueError::timestamp_too_early);
    parent = header_by(1, 1, top - 2000);
    EXPECT_EQ(validate_clique(genesis, header_by(2, 2, top), parent, {}), std::nullopt);
}

TEST_F(Clique, OnlyGenesisSealersMaySeal)
{
    auto h = header_by(1, 1, 2000);
    h.sealer = derive_robot_key(7, 99).value().address();
    EXPECT_EQ(validate_clique(genesis, h, tree.head().header, {}), CliqueError::unauthorized_sealer);
}

TEST_F(Clique, DifficultyIsTwoInTurnAndOneOutOfTurn)
{
    auto in = header_by(1, 1, 2000);
    in.difficulty = 1;
    EXPECT_EQ(validate_clique(genesis, in, tree.head().header, {}), CliqueError::wrong_difficulty);
    auto out = header_by(3, 1, 2000);
    EXPECT_EQ(out.difficulty, 1u);
    EXPECT_EQ(validate_clique(genesis, out, tree.head().header, {}), std::nullopt);
    out.difficulty = 2;
    EXPECT_EQ(validate_clique(genesis, out, tree.head().header, {}), CliqueError::wrong_difficulty);
}

TEST_F(Clique, ASealerSignsAtMostOneOfSignerLimitConsecutiveBlocks)
{
    // N = 5: SIGNER_LIMIT = 3, so a sealer must not have signed either of the 2 previous blocks.
    ASSERT_EQ(signer_limit(5), 3u);
    auto parent = header_by(1, 1, 2000);
    const std::vector<Address> parent_and_grandparent = {sealer(0).address(), sealer(1).address()};
    EXPECT_EQ(validate_clique(genesis, header_by(1, 2, 4000), parent, parent_and_grandparent),
              CliqueError::recently_signed);
    EXPECT_EQ(validate_clique(genesis, header_by(0, 2, 4000), parent, parent_and_grandparent),
              CliqueError::recently_signed);
    EXPECT_EQ(validate_clique(genesis, header_by(2, 2, 4000), parent, parent_and_grandparent), std::nullopt);
    // Three blocks back is outside the window.
    const std::vector<Address> window = {sealer(3).address(), sealer(4).address(), sealer(0).address()};
    EXPECT_EQ(validate_clique(genesis, header_by(0, 2, 4000), parent, window), std::nullopt);
}

TEST_F(Clique, TheInTurnSealerSealsOnePeriodAfterTheHead)
{
    SealingSchedule s(genesis, sealer(1).address(), Rng(1));
    s.on_head(tree.head().header, {});
    EXPECT_EQ(s.seal_time(), TimestampMs{2000});
}

TEST_F(Clique, OutOfTurnSealersWaitARandomWiggleBelowHalfNPlusOneTimes500ms)
{
    std::set<TimestampMs> seen;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        SealingSchedule s(genesis, sealer(3).address(), Rng(seed));
        s.on_head(tree.head().header, {});
        ASSERT_TRUE(s.seal_time());
        EXPECT_GE(*s.seal_time(), 2000u);
        EXPECT_LT(*s.seal_time(), 2000u + 3 * 500);
        seen.insert(*s.seal_time());
    }
    EXPECT_GT(seen.size(), 50u);
}

TEST_F(Clique, ARecentSignerHasNoSealTime)
{
    SealingSchedule s(genesis, sealer(1).address(), Rng(1));
    const auto block = child(tree, g, 1, 2000);
    s.on_head(block.header, std::vector<Address>{sealer(1).address()});
    EXPECT_EQ(s.seal_time(), std::nullopt);
}

TEST_F(Clique, BuiltBlocksPassEveryRuleAndAreDeterministic)
{
    const auto a = child(tree, g, 3, 2400, {tx(0, 0)});
    const auto b = child(tree, g, 3, 2400, {tx(0, 0)});
    EXPECT_EQ(block_hash(a), block_hash(b));
    EXPECT_EQ(a.header.difficulty, difficulty_out_of_turn);
    EXPECT_EQ(tree.add(a, 2400).status, AddStatus::accepted);
    EXPECT_EQ(tree.head_hash(), block_hash(a));
}

TEST_F(Clique, BuildLeavesOutTransactionsWhoseNonceDoesNotFit)
{
    const auto b = child(tree, g, 1, 2000, {tx(0, 1), tx(2, 0), tx(2, 0)});
    ASSERT_EQ(b.transactions.size(), 1u);
    EXPECT_EQ(b.transactions[0].from, sealer(2).address());
}

} // namespace
} // namespace swarm::chain::test
