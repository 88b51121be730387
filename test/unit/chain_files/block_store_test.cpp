// The block store (node/chain_files/block_store.hpp): records round-trip, a torn tail at any byte
// is ignored and cut with every earlier block kept, damage is detected, and a file that is not
// this chain's store is refused with its reason.
#include "node/chain_files/block_store.hpp"

#include "common/file_error.hpp"
#include "node/chain/genesis.hpp"
#include "test/unit/consensus/chain_fixture.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarm::chain_files {
namespace {

namespace fs = std::filesystem;

class BlockStoreTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() / ("swarm_block_store_test_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        // Four blocks in a row, the second with a transaction: records of different sizes.
        chain::BlockTree tree(chain.genesis);
        chain::Hash parent = tree.head_hash();
        for (chain::BlockNumber n = 1; n <= 4; ++n) {
            std::vector<chain::Transaction> txs;
            if (n == 2)
                txs.push_back(chain.tx(0, 0));
            const auto block = chain.child(tree, parent, chain.in_turn_for(n), n * 2000, txs);
            EXPECT_EQ(tree.add(block, n * 2000).status, chain::AddStatus::accepted);
            parent = chain::block_hash(block);
            blocks.push_back(block);
        }
        genesis = {chain::genesis_hash(chain.genesis), "5eed5eed5eed5eed"};
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string path(const std::string& name = "node-0.blocks") const { return (dir / name).string(); }

    /// A store of `blocks`, closed.
    void write_store(const std::string& file) const
    {
        BlockStore store(file, genesis);
        for (const auto& b : blocks)
            store.append(b);
        store.close();
    }

    static std::string bytes_of(const std::string& file)
    {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /// The message of the FileError that parsing `bytes` throws.
    std::string parse_error(const std::string& bytes) const
    {
        try {
            (void)parse_block_store(bytes, genesis, "s.blocks");
        } catch (const FileError& e) {
            return e.what();
        }
        return "(no error)";
    }

    chain::test::ChainFixture chain{4};
    StoreOwner genesis; ///< this run's chain and id
    std::vector<chain::Block> blocks;
    fs::path dir;
};

TEST(BlockStoreFormat, TheChecksumIsCrc32c)
{
    EXPECT_EQ(crc32c("123456789"), 0xe3069283u); // the check value of CRC-32C (RFC 3720, B.4)
    EXPECT_EQ(crc32c(""), 0u);
}

TEST_F(BlockStoreTest, BlocksComeBackInTheOrderTheyWereAppended)
{
    write_store(path());
    const auto bytes = bytes_of(path());
    EXPECT_EQ(bytes.substr(0, block_store_header_size), block_store_header(genesis));
    EXPECT_EQ(bytes.substr(0, 8), "SWBLOCKS");
    const auto stored = read_block_store(path(), genesis);
    EXPECT_EQ(stored.blocks, blocks);
    EXPECT_EQ(stored.valid_bytes, bytes.size());
    EXPECT_EQ(stored.torn_bytes, 0u);
    // Each record is its length, the checksum of its payload, and the block's canonical encoding.
    const auto record = block_store_record(blocks[0]);
    const auto payload = chain::encode(blocks[0]);
    EXPECT_EQ(record.size(), 8 + payload.size());
    EXPECT_EQ(record.substr(8), std::string(payload.begin(), payload.end()));
    EXPECT_EQ(bytes.substr(block_store_header_size, record.size()), record);
}

TEST_F(BlockStoreTest, AppendingToAReopenedStoreKeepsWhatItHeld)
{
    {
        BlockStore store(path(), genesis);
        store.append(blocks[0]);
        store.append(blocks[1]);
        EXPECT_EQ(read_block_store(path(), genesis).blocks.size(), 0u) << "pending until flushed";
        store.flush();
        EXPECT_EQ(read_block_store(path(), genesis).blocks.size(), 2u) << "a kill -9 now keeps both";
        store.close();
    }
    const auto first = read_block_store(path(), genesis);
    BlockStore store(path(), genesis, first.valid_bytes);
    store.append(blocks[2]);
    store.append(blocks[3]);
    store.close();
    EXPECT_EQ(read_block_store(path(), genesis).blocks, blocks);
}

TEST_F(BlockStoreTest, ATornTailAtEveryByteOfTheLastRecordKeepsEveryEarlierBlockAndIsCutOnReopening)
{
    write_store(path("whole.blocks"));
    const auto whole = bytes_of(path("whole.blocks"));
    const std::size_t last = whole.size() - block_store_record(blocks.back()).size();
    const std::vector<chain::Block> earlier(blocks.begin(), blocks.end() - 1);
    for (std::size_t cut = last; cut < whole.size(); ++cut) {
        SCOPED_TRACE("cut at byte " + std::to_string(cut));
        std::ofstream(path(), std::ios::binary | std::ios::trunc) << whole.substr(0, cut);
        const auto stored = read_block_store(path(), genesis);
        EXPECT_EQ(stored.blocks, earlier);
        EXPECT_EQ(stored.valid_bytes, last);
        EXPECT_EQ(stored.torn_bytes, cut - last);
        EXPECT_EQ(stored.torn_reason.empty(), cut == last);
        EXPECT_EQ(bytes_of(path()).size(), cut) << "reading changes nothing";
        // Reopened to append, the torn tail is gone and the next record follows the last whole one.
        BlockStore store(path(), genesis, stored.valid_bytes);
        store.append(blocks.back());
        store.close();
        EXPECT_EQ(bytes_of(path()), whole);
    }
}

TEST_F(BlockStoreTest, ATornHeaderIsAnEmptyStoreAndReopeningWritesItAgain)
{
    const auto header = block_store_header(genesis);
    for (std::size_t cut = 0; cut < header.size(); ++cut) {
        std::ofstream(path(), std::ios::binary | std::ios::trunc) << header.substr(0, cut);
        const auto stored = read_block_store(path(), genesis);
        EXPECT_TRUE(stored.blocks.empty());
        EXPECT_EQ(stored.valid_bytes, 0u);
        EXPECT_EQ(stored.torn_bytes, cut);
        BlockStore store(path(), genesis, stored.valid_bytes);
        store.close();
        EXPECT_EQ(bytes_of(path()), header);
    }
}

TEST_F(BlockStoreTest, AMissingOrEmptyFileIsAnEmptyStore)
{
    const auto missing = read_block_store(path("missing.blocks"), genesis);
    EXPECT_TRUE(missing.blocks.empty());
    EXPECT_EQ(missing.valid_bytes, 0u);
    EXPECT_FALSE(fs::exists(path("missing.blocks"))) << "reading creates nothing";
    std::ofstream(path("empty.blocks")).close();
    const auto empty = read_block_store(path("empty.blocks"), genesis);
    EXPECT_TRUE(empty.blocks.empty());
    EXPECT_EQ(empty.torn_bytes, 0u);
}

TEST_F(BlockStoreTest, ABitFlipInTheLastRecordIsATornTailAndInAnEarlierOneAnError)
{
    write_store(path());
    const auto whole = bytes_of(path());
    const std::size_t last = whole.size() - block_store_record(blocks.back()).size();
    auto flipped = whole;
    flipped[last + 8 + 20] = static_cast<char>(flipped[last + 8 + 20] ^ 0x10); // in the payload
    const auto stored = parse_block_store(flipped, genesis, "s.blocks");
    EXPECT_EQ(stored.blocks.size(), blocks.size() - 1);
    EXPECT_EQ(stored.torn_reason, "a bad checksum");

    // Damage before whole records is no torn append: refused, so that no block after it is lost.
    auto early = whole;
    const std::size_t second = block_store_header_size + block_store_record(blocks[0]).size();
    early[second + 8 + 5] = static_cast<char>(early[second + 8 + 5] ^ 0x01);
    EXPECT_EQ(parse_error(early), "block store s.blocks: record 2 at byte " + std::to_string(second) +
                                      " is damaged (a bad checksum) and whole records follow it: not a torn tail");
}

TEST_F(BlockStoreTest, ARecordThatPassesItsChecksumButDoesNotDecodeIsAnError)
{
    std::string junk = "not a block";
    std::string record;
    for (int shift = 24; shift >= 0; shift -= 8)
        record.push_back(static_cast<char>((junk.size() >> shift) & 0xff));
    const auto crc = crc32c(junk);
    for (int shift = 24; shift >= 0; shift -= 8)
        record.push_back(static_cast<char>((crc >> shift) & 0xff));
    record += junk;
    const auto error = parse_error(block_store_header(genesis) + record);
    EXPECT_EQ(error.rfind("block store s.blocks: record 1 at byte 60 passes its checksum but does not decode (", 0), 0u)
        << error;
}

TEST_F(BlockStoreTest, AFileThatIsNotThisChainsStoreIsRefusedWithItsReason)
{
    EXPECT_EQ(parse_error("{\"tick\":0}\n"),
              "block store s.blocks: not a block store (its first bytes are not \"SWBLOCKS\")");
    EXPECT_EQ(parse_error("SWB\n"), "block store s.blocks: not a block store (its first bytes are not \"SWBLOCKS\")");
    auto version = block_store_header(genesis);
    version[11] = 1; // the first format, whose header named no run
    EXPECT_EQ(parse_error(version), "block store s.blocks: format version 1, this program reads 2");
    StoreOwner other = genesis;
    other.genesis[0] ^= 0xff;
    EXPECT_EQ(parse_error(block_store_header(other)).rfind("block store s.blocks: the chain of another genesis (", 0),
              0u);
    // Another run of the same config and seed: the same genesis, blocks that all validate.
    StoreOwner rerun = genesis;
    rerun.run_id = "0123456789abcdef";
    BlockStore(path("rerun.blocks"), rerun).close();
    EXPECT_EQ(parse_error(bytes_of(path("rerun.blocks"))),
              "block store s.blocks: the store of another run (run id 0123456789abcdef, this run's is "
              "5eed5eed5eed5eed): a node restarts only from its own run's store");
    std::string garbled = block_store_header(genesis);
    garbled[block_store_header_size - 1] = '\n';
    EXPECT_EQ(parse_error(garbled).rfind("block store s.blocks: the store of another run (run id 0x", 0), 0u);
    EXPECT_THROW((void)block_store_header({genesis.genesis, "short"}), std::invalid_argument);
    EXPECT_EQ(parse_error(block_store_header(other).substr(0, 20)),
              "block store s.blocks: a damaged header (20 bytes)");
}

TEST_F(BlockStoreTest, OneWriterAtATime)
{
    BlockStore first(path(), genesis);
    try {
        BlockStore second(path(), genesis, block_store_header_size);
        FAIL() << "two writers of one store";
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot open block store " + path() + ": another process holds it (a node of this robot still runs)");
    }
}

TEST_F(BlockStoreTest, AStoreOnAFullDiskThrowsAFileErrorNamingIt)
{
    try {
        BlockStore store("/dev/full", genesis);
        FAIL() << "the header's write to a full disk went unnoticed";
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write block store /dev/full: No space left on device");
    }
}

} // namespace
} // namespace swarm::chain_files
