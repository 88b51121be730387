// Blocks (node/chain/block.hpp): encoding round trip and refusal of every malformed class, the
// seal and block hashes, and each BlockError of the context-free check.
#include "node/chain/block.hpp"

#include "fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

class BlockTest : public ChainFixture {
protected:
    Block block = sealed_block(robot_key(1), some_txs());
};

constexpr std::size_t header_size = 1 + 32 + 8 + 8 + 20 + 4 + 32 + 32;

TEST_F(BlockTest, HeaderRoundTrips)
{
    const Bytes b = encode(block.header);
    EXPECT_EQ(b.size(), header_size);
    EXPECT_EQ(b[0], block_format_version);
    const auto back = decode_header(b);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, block.header);
}

TEST_F(BlockTest, BlockRoundTrips)
{
    for (const Block& b : {block, sealed_block(robot_key(0), {})}) {
        const auto back = decode_block(encode(b));
        ASSERT_TRUE(back) << to_string(back.error());
        EXPECT_EQ(*back, b);
        EXPECT_EQ(block_hash(*back), block_hash(b));
    }
}

TEST_F(BlockTest, EveryPrefixIsTruncated)
{
    const Bytes b = encode(block);
    for (std::size_t n = 0; n < b.size(); ++n) {
        const auto r = decode_block(prefix(b, n));
        ASSERT_FALSE(r) << "prefix of " << n << " bytes";
        EXPECT_EQ(r.error(), DecodeError::truncated) << "prefix of " << n << " bytes";
    }
    const Bytes h = encode(block.header);
    for (std::size_t n = 0; n < h.size(); ++n)
        EXPECT_EQ(decode_header(prefix(h, n)).error(), DecodeError::truncated) << "prefix of " << n << " bytes";
}

TEST_F(BlockTest, TrailingBytesAreRefused)
{
    Bytes b = encode(block);
    b.push_back(0);
    EXPECT_EQ(decode_block(b).error(), DecodeError::trailing_bytes);
    Bytes h = encode(block.header);
    h.push_back(0);
    EXPECT_EQ(decode_header(h).error(), DecodeError::trailing_bytes);
}

TEST_F(BlockTest, TransactionCountAboveTheBoundIsOversized)
{
    for (const std::uint32_t n : {std::uint32_t{max_block_transactions + 1}, std::uint32_t{0xFFFFFFFF}}) {
        Bytes b = encode(block);
        put_u32(b, header_size, n);
        EXPECT_EQ(decode_block(b).error(), DecodeError::oversized) << n;
    }
}

TEST_F(BlockTest, MaxTransactionsDecode)
{
    const Transaction tx = signed_tx(robot_key(0), 0, ConfirmFire{1});
    Block b = sealed_block(robot_key(0), std::vector<Transaction>(max_block_transactions, tx));
    const auto back = decode_block(encode(b));
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(back->transactions.size(), max_block_transactions);
}

TEST_F(BlockTest, InputAboveMaxBlockSizeIsOversizedBeforeDecoding)
{
    Bytes b = encode(block);
    b.resize(max_block_size + 1); // a valid block followed by zeros
    EXPECT_EQ(decode_block(b).error(), DecodeError::oversized);
}

TEST_F(BlockTest, UnknownVersionIsRefused)
{
    Bytes b = encode(block);
    b[0] = 2;
    EXPECT_EQ(decode_block(b).error(), DecodeError::unknown_version);
    Bytes h = encode(block.header);
    h[0] = 0;
    EXPECT_EQ(decode_header(h).error(), DecodeError::unknown_version);
    // The first embedded transaction's version byte.
    Bytes t = encode(block);
    t[header_size + 4] = 9;
    EXPECT_EQ(decode_block(t).error(), DecodeError::unknown_version);
}

TEST_F(BlockTest, UnknownCallTagInATransactionIsRefused)
{
    Bytes b = encode(block);
    b[header_size + 4 + 1 + 20 + 8] = 7;
    EXPECT_EQ(decode_block(b).error(), DecodeError::unknown_tag);
}

// The decoder on random and mutated bytes; test/fuzz/chain_codec (every decoder, any bytes) and
// test/fuzz/chain_rules (changed and re-sealed blocks) go much further.
TEST_F(BlockTest, RandomBytesDecodeToTheirOwnEncodingOrFailWithANamedReason)
{
    for (const auto& b : random_inputs(2000, 400)) {
        const auto r = decode_block(b);
        if (r) {
            EXPECT_EQ(encode(*r), b);
        } else {
            EXPECT_NE(to_string(r.error()), "unknown");
        }
    }
}

TEST_F(BlockTest, AMutatedBlockThatDecodesFailsTheCheckUnlessItIsTheOriginal)
{
    // Valid blocks with a few random bytes changed reach deep into the decoder; every byte is
    // covered by the seal, the tx root or a transaction's signature.
    const Bytes valid = encode(block);
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::size_t> pos(0, valid.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    int decoded = 0;
    for (int i = 0; i < 3000; ++i) {
        Bytes b = valid;
        for (int k = 0; k < 3; ++k)
            b[pos(rng)] = static_cast<std::uint8_t>(byte(rng));
        const auto r = decode_block(b);
        if (!r)
            continue;
        ++decoded;
        EXPECT_EQ(encode(*r), b);
        EXPECT_EQ(check(*r, genesis).has_value(), b != valid) << "mutation " << i;
    }
    EXPECT_GT(decoded, 1000) << "most mutations keep the structure";
}

// ---- hashes -------------------------------------------------------------------------------------

TEST_F(BlockTest, SameInputsGiveTheSameHashes)
{
    // Two independent builds from derived keys: reruns of a (config, seed) give identical chains.
    const Block again = sealed_block(derive_robot_key(fixture_seed, 1).value(), some_txs());
    EXPECT_EQ(again, block);
    EXPECT_EQ(block_hash(again), block_hash(block));
    EXPECT_EQ(seal_hash(again.header), seal_hash(block.header));
    EXPECT_EQ(tx_root(again.transactions), tx_root(block.transactions));
}

TEST_F(BlockTest, BlockHashIsPinned)
{
    // Any change to the encoding, the tags or the key derivation shows up here.
    EXPECT_EQ(to_hex(block_hash(block)), "ccf04a23f93383d8942616ab90d4c816f5c085c3b75a11ea60689d89ee3d85bb");
}

TEST_F(BlockTest, SealHashCoversEveryHeaderField)
{
    const Hash base = seal_hash(block.header);
    std::vector<BlockHeader> changed(7, block.header);
    changed[0].parent[31] ^= 1;
    changed[1].number += 1;
    changed[2].timestamp += 1;
    changed[3].sealer[0] ^= 1;
    changed[4].difficulty = 1;
    changed[5].tx_root[0] ^= 1;
    changed[6].state_root[0] ^= 1;
    for (std::size_t i = 0; i < changed.size(); ++i)
        EXPECT_NE(seal_hash(changed[i]), base) << "field " << i;
}

TEST_F(BlockTest, BlockHashCommitsToTheSeal)
{
    Block other = block;
    other.seal[10] ^= 1;
    EXPECT_NE(block_hash(other), block_hash(block));
    EXPECT_NE(block_hash(block), seal_hash(block.header)); // different tags
    // ... but not to the transactions directly: they are committed through tx_root.
    Block same_header = block;
    same_header.transactions.clear();
    EXPECT_EQ(block_hash(same_header), block_hash(block));
}

TEST_F(BlockTest, TxRootCommitsToEveryTransactionAndTheOrder)
{
    auto txs = some_txs();
    const Hash base = tx_root(txs);
    EXPECT_NE(tx_root({}), base);
    std::swap(txs[0], txs[1]);
    EXPECT_NE(tx_root(txs), base);
    txs = some_txs();
    txs.pop_back();
    EXPECT_NE(tx_root(txs), base);
    txs = some_txs();
    txs[2].signature[0] ^= 1;
    EXPECT_NE(tx_root(txs), base);
}

TEST_F(BlockTest, SealSetsTheSealerAndSignsTheSealHash)
{
    const auto k = robot_key(4);
    Block b = block;
    seal(b, k);
    EXPECT_EQ(b.header.sealer, k.address());
    const Hash h = seal_hash(b.header);
    EXPECT_TRUE(verify(k.public_key(), h.data(), h.size(), b.seal));
}

// ---- check: one accepted case and one violating case per reason ---------------------------------

TEST_F(BlockTest, CheckAcceptsBlocksOfEverySealerInAndOutOfTurn)
{
    for (std::uint32_t r = 0; r < fixture_robots; ++r)
        for (const std::uint32_t difficulty : {1u, 2u})
            EXPECT_EQ(check(sealed_block(robot_key(r), some_txs(), difficulty), genesis), std::nullopt)
                << "robot " << r << " difficulty " << difficulty;
    EXPECT_EQ(check(sealed_block(robot_key(0), {}), genesis), std::nullopt);
}

TEST_F(BlockTest, CheckRefusesTooManyTransactions)
{
    const Transaction tx = signed_tx(robot_key(0), 0, ConfirmFire{1});
    EXPECT_EQ(check(sealed_block(robot_key(0), std::vector<Transaction>(max_block_transactions, tx)), genesis),
              std::nullopt);
    EXPECT_EQ(check(sealed_block(robot_key(0), std::vector<Transaction>(max_block_transactions + 1, tx)), genesis),
              BlockError::oversized);
}

TEST_F(BlockTest, CheckRefusesBadDifficulty)
{
    for (const std::uint32_t d : {0u, 3u, 0xFFFFFFFFu})
        EXPECT_EQ(check(sealed_block(robot_key(0), some_txs(), d), genesis), BlockError::bad_difficulty) << d;
}

TEST_F(BlockTest, CheckRefusesUnknownSealer)
{
    EXPECT_EQ(check(sealed_block(outsider_key(), some_txs()), genesis), BlockError::unknown_sealer);
}

TEST_F(BlockTest, CheckRefusesBadSeal)
{
    Block b = block;
    b.seal[0] ^= 0x80;
    EXPECT_EQ(check(b, genesis), BlockError::bad_seal);
    // A header field changed after sealing.
    b = block;
    b.header.timestamp += 1;
    EXPECT_EQ(check(b, genesis), BlockError::bad_seal);
    // Another sealer's name on this seal.
    b = block;
    b.header.sealer = robot_key(2).address();
    EXPECT_EQ(check(b, genesis), BlockError::bad_seal);
}

TEST_F(BlockTest, CheckRefusesBadTxRoot)
{
    // Sealed over a wrong root: the seal is valid, the root is not.
    Block b;
    b.header = block.header;
    b.transactions = some_txs();
    b.header.tx_root = tx_root({});
    seal(b, robot_key(1));
    EXPECT_EQ(check(b, genesis), BlockError::bad_tx_root);
    // A transaction dropped from a valid block.
    b = block;
    b.transactions.pop_back();
    EXPECT_EQ(check(b, genesis), BlockError::bad_tx_root);
}

TEST_F(BlockTest, CheckRefusesABadTransaction)
{
    auto txs = some_txs();
    txs[1].signature[5] ^= 1; // bad_signature
    EXPECT_EQ(check(sealed_block(robot_key(1), txs), genesis), BlockError::bad_transaction);
    txs = some_txs();
    txs.push_back(signed_tx(outsider_key(), 0, ConfirmFire{0})); // unknown_sender
    EXPECT_EQ(check(sealed_block(robot_key(1), txs), genesis), BlockError::bad_transaction);
}

TEST_F(BlockTest, DecodeAndCheck)
{
    const auto ok = decode_and_check_block(encode(block), genesis);
    ASSERT_TRUE(ok);
    EXPECT_EQ(*ok, block);
    EXPECT_EQ(decode_and_check_block(prefix(encode(block), 50), genesis).error(), BlockError::malformed);
    Bytes big = encode(block);
    put_u32(big, header_size, max_block_transactions + 1);
    EXPECT_EQ(decode_and_check_block(big, genesis).error(), BlockError::oversized);
    Bytes tampered = encode(block);
    tampered.back() ^= 1; // last byte of the seal
    EXPECT_EQ(decode_and_check_block(tampered, genesis).error(), BlockError::bad_seal);
}

TEST(BlockError, EveryReasonHasAName)
{
    EXPECT_EQ(to_string(BlockError::malformed), "malformed");
    EXPECT_EQ(to_string(BlockError::oversized), "oversized");
    EXPECT_EQ(to_string(BlockError::unknown_sealer), "unknown_sealer");
    EXPECT_EQ(to_string(BlockError::bad_seal), "bad_seal");
    EXPECT_EQ(to_string(BlockError::bad_difficulty), "bad_difficulty");
    EXPECT_EQ(to_string(BlockError::bad_tx_root), "bad_tx_root");
    EXPECT_EQ(to_string(BlockError::bad_transaction), "bad_transaction");
}

} // namespace
} // namespace swarm::chain::test
