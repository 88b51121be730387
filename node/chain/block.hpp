#pragma once
#include "node/chain/encoding.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/result.hpp"
#include "node/chain/transaction.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::chain {

struct Genesis;

struct BlockHeader {
    Hash parent{};
    BlockNumber number = 0;
    TimestampMs timestamp = 0; ///< ms of sim time
    Address sealer{};
    std::uint32_t difficulty = 0; ///< EIP-225: 2 in turn, 1 out of turn
    Hash tx_root{};
    Hash state_root{}; ///< after applying this block's transactions
    friend bool operator==(const BlockHeader&, const BlockHeader&) = default;
};

struct Block {
    BlockHeader header;
    std::vector<Transaction> transactions;
    Signature seal{}; ///< the sealer's signature over the seal hash of the header
    friend bool operator==(const Block&, const Block&) = default;
};

/// The format version that encode(const BlockHeader&) writes first.
inline constexpr std::uint8_t block_format_version = 1;
/// At most this many transactions in one block.
inline constexpr std::size_t max_block_transactions = 1024;
/// At most this many bytes in an encoded block.
inline constexpr std::size_t max_block_size = 1024 * 1024;

/// Version byte, parent, number, timestamp, sealer, difficulty, tx root, state root.
Bytes encode(const BlockHeader& header);
void encode(Encoder& out, const BlockHeader& header);
BlockHeader decode_header(Decoder& in);
Result<BlockHeader, DecodeError> decode_header(const Bytes& data);

/// The header's encoding, the transaction count, each transaction's encoding, the seal.
Bytes encode(const Block& block);
/// The inverse of encode(); refuses (oversized) inputs above max_block_size before reading them
/// and counts above max_block_transactions.
Result<Block, DecodeError> decode_block(const Bytes& data);

/// What the sealer signs: a tagged hash of every header field. geth's SealHash leaves out the
/// signature, which lives in extraData; here the seal is outside the header, so the whole header
/// is covered, sealer address included (Ed25519 has no public-key recovery, unlike geth's ecrecover,
/// so the sealer is named explicitly and the seal proves the name).
Hash seal_hash(const BlockHeader& header);
/// The block's identity: a tagged hash of the header's encoding and the seal. It commits to the
/// seal, as geth's header hash does, so two seals of one header are two blocks.
Hash block_hash(const Block& block);
/// A block seen with its block_hash(), computed once where the block was sealed or came off the
/// wire and carried from there into the tree. Made only by hashing, so the hash is the block's;
/// it refers to a block that outlives it.
class HashedBlock {
public:
    explicit HashedBlock(const Block& block) : m_block(&block), m_hash(block_hash(block)) {}
    const Block& block() const { return *m_block; }
    const Hash& hash() const { return m_hash; }

private:
    const Block* m_block;
    Hash m_hash;
};
/// A tagged hash of the concatenated tx_hash() of `transactions`, in block order.
Hash tx_root(const std::vector<Transaction>& transactions);

/// Sets header.sealer to the key's address and the seal to its signature of seal_hash(header).
/// Fill in every other header field (tx_root included) first.
void seal(Block& block, const KeyPair& key);

/// Why a block is invalid on its own, without its parent.
enum class BlockError {
    malformed,       ///< the bytes do not decode
    oversized,       ///< above max_block_size bytes or max_block_transactions transactions
    unknown_sealer,  ///< the sealer is not in the genesis
    bad_seal,        ///< the seal does not verify with the sealer's key
    bad_difficulty,  ///< EIP-225: difficulty must be 1 (out of turn) or 2 (in turn)
    bad_tx_root,     ///< header.tx_root is not tx_root(transactions)
    bad_transaction, ///< a transaction fails check(const Transaction&, ...)
};
std::string_view to_string(BlockError e);

/// Context-free check (Bitcoin Core's CheckBlock): sizes, difficulty in {1, 2}, known sealer,
/// tx root, seal, every transaction. The Clique rules against the parent (in turn, recent
/// signers, timestamps) and the transactions' effect on the state are checked elsewhere. Not for
/// block 0, which nobody seals (genesis_block()).
[[nodiscard]] std::optional<BlockError> check(const Block& block, const Genesis& genesis);

/// Decodes and checks a block received from a peer: oversized for DecodeError::oversized,
/// malformed for every other decoding failure, then check().
[[nodiscard]] Result<Block, BlockError> decode_and_check_block(const Bytes& data, const Genesis& genesis);

} // namespace swarm::chain
