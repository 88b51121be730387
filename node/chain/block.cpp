#include "node/chain/block.hpp"

#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"

namespace swarm::chain {
namespace {

constexpr std::string_view seal_tag = "swarmswitch/block/seal";
constexpr std::string_view hash_tag = "swarmswitch/block";
constexpr std::string_view tx_root_tag = "swarmswitch/block/tx_root";

// EIP-225: DIFF_NOTURN = 1, DIFF_INTURN = 2.
constexpr std::uint32_t diff_noturn = 1;
constexpr std::uint32_t diff_inturn = 2;

// The encoded sizes, to show that max_block_transactions keeps every block within max_block_size,
// so check() of a decoded or locally built block needs no second size bound.
constexpr std::size_t header_size = 1 + 32 + 8 + 8 + 20 + 4 + 32 + 32;
constexpr std::size_t max_tx_size = 1 + 20 + 8 + 1 + 8 + 64; // report_fire is the longest call
static_assert(header_size + 4 + max_block_transactions * max_tx_size + 64 <= max_block_size);

} // namespace

void encode(Encoder& out, const BlockHeader& h)
{
    out.u8(block_format_version);
    out.fixed(h.parent);
    out.u64(h.number);
    out.u64(h.timestamp);
    out.fixed(h.sealer);
    out.u32(h.difficulty);
    out.fixed(h.tx_root);
    out.fixed(h.state_root);
}

Bytes encode(const BlockHeader& header)
{
    Encoder out;
    encode(out, header);
    return out.take();
}

BlockHeader decode_header(Decoder& in)
{
    BlockHeader h;
    if (in.u8() != block_format_version) {
        in.fail(DecodeError::unknown_version); // a truncated input keeps its first error
        return h;
    }
    h.parent = in.fixed<32>();
    h.number = in.u64();
    h.timestamp = in.u64();
    h.sealer = in.fixed<20>();
    // Any difficulty decodes; check() decides whether it is a valid one.
    h.difficulty = in.u32();
    h.tx_root = in.fixed<32>();
    h.state_root = in.fixed<32>();
    return h;
}

Result<BlockHeader, DecodeError> decode_header(const Bytes& data)
{
    Decoder in(data);
    BlockHeader h = decode_header(in);
    if (const auto e = in.finish())
        return *e;
    return h;
}

Bytes encode(const Block& block)
{
    Encoder out;
    encode(out, block.header);
    out.count(block.transactions.size());
    for (const auto& tx : block.transactions)
        encode(out, tx);
    out.fixed(block.seal);
    return out.take();
}

Result<Block, DecodeError> decode_block(const Bytes& data)
{
    // Refuse before reading: a peer cannot make us parse more than one block's worth of bytes.
    if (data.size() > max_block_size)
        return DecodeError::oversized;
    Decoder in(data);
    Block block;
    block.header = decode_header(in);
    const std::size_t n = in.count(max_block_transactions);
    block.transactions.reserve(n); // bounded by max_block_transactions
    for (std::size_t i = 0; i < n && in.ok(); ++i)
        block.transactions.push_back(decode_transaction(in));
    block.seal = in.fixed<64>();
    if (const auto e = in.finish())
        return *e;
    return block;
}

Hash seal_hash(const BlockHeader& header) { return tagged_hash(seal_tag, encode(header)); }

Hash block_hash(const Block& block)
{
    Encoder out;
    encode(out, block.header);
    out.fixed(block.seal);
    return tagged_hash(hash_tag, out.data());
}

Hash tx_root(const std::vector<Transaction>& transactions)
{
    // A flat list rather than a Merkle tree: nodes always ship whole blocks (no light clients), so
    // inclusion proofs are not needed; the root still commits to every transaction and the order.
    Bytes hashes;
    hashes.reserve(32 * transactions.size());
    for (const auto& tx : transactions) {
        const Hash h = tx_hash(tx);
        hashes.insert(hashes.end(), h.begin(), h.end());
    }
    return tagged_hash(tx_root_tag, hashes);
}

void seal(Block& block, const KeyPair& key)
{
    block.header.sealer = key.address();
    const Hash h = seal_hash(block.header);
    block.seal = key.sign(h.data(), h.size());
}

std::string_view to_string(BlockError e)
{
    switch (e) {
    case BlockError::malformed: return "malformed";
    case BlockError::oversized: return "oversized";
    case BlockError::unknown_sealer: return "unknown_sealer";
    case BlockError::bad_seal: return "bad_seal";
    case BlockError::bad_difficulty: return "bad_difficulty";
    case BlockError::bad_tx_root: return "bad_tx_root";
    case BlockError::bad_transaction: return "bad_transaction";
    }
    return "unknown";
}

std::optional<BlockError> check(const Block& block, const Genesis& genesis)
{
    // Cheapest first, signatures last: a peer's junk costs us as little as possible.
    if (block.transactions.size() > max_block_transactions)
        return BlockError::oversized;
    const auto& h = block.header;
    // EIP-225: difficulty is DIFF_INTURN (2) or DIFF_NOTURN (1); which one is right depends on the
    // parent's number and is checked with the Clique rules.
    if (h.difficulty != diff_noturn && h.difficulty != diff_inturn)
        return BlockError::bad_difficulty;
    // EIP-225 lets sealers vote signers in and out; this swarm's signer set is fixed in the
    // genesis (every robot is a sealer), so only genesis sealers may seal.
    const auto index = genesis.sealer_index(h.sealer);
    if (!index)
        return BlockError::unknown_sealer;
    if (h.tx_root != tx_root(block.transactions))
        return BlockError::bad_tx_root;
    const Hash sh = seal_hash(h);
    if (!verify(genesis.sealers[*index].key, sh.data(), sh.size(), block.seal))
        return BlockError::bad_seal;
    for (const auto& tx : block.transactions)
        if (check(tx, genesis))
            return BlockError::bad_transaction;
    return std::nullopt;
}

Result<Block, BlockError> decode_and_check_block(const Bytes& data, const Genesis& genesis)
{
    auto decoded = decode_block(data);
    if (!decoded)
        return decoded.error() == DecodeError::oversized ? BlockError::oversized : BlockError::malformed;
    if (const auto e = check(*decoded, genesis))
        return *e;
    return std::move(decoded).value();
}

} // namespace swarm::chain
