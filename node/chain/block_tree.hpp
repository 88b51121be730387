#pragma once
// Every valid block a node has seen, and its choice of head. Blocks arrive in any order: one
// whose parent is unknown waits (bounded) until the parent comes; one stamped in the future
// waits until the local clock reaches it.
#include "node/chain/block.hpp"
#include "node/chain/chain_state.hpp"
#include "node/chain/clique.hpp"
#include "node/chain/genesis.hpp"

#include <map>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

namespace swarm::chain {

/// A rule of the tree itself (the others come from the block, Clique and nonce checks).
enum class TreeError {
    bad_state_root, ///< the transactions do not lead to header.state_root
    bad_genesis,    ///< a block 0 other than our genesis
};
std::string_view to_string(TreeError e);

/// Why a block was refused, whichever check refused it.
using Rejection = std::variant<BlockError, CliqueError, NonceError, TreeError>;
std::string to_string(const Rejection& r);

/// The head moved: from old_head to new_head, through their common ancestor.
struct HeadChange {
    Hash old_head{};
    Hash new_head{};
    BlockNumber old_height = 0;
    BlockNumber new_height = 0;
    Hash common_ancestor{};
    /// Transactions of blocks that left the canonical chain and are not on the new one: a
    /// node returns them to its pool (a reorg must not lose a confirmation).
    std::vector<Transaction> abandoned;
    /// Blocks that joined the canonical chain, oldest first.
    std::vector<Hash> added;
    bool reorg() const { return common_ancestor != old_head; }
};

enum class AddStatus {
    accepted,  ///< now in the tree (maybe as the head, maybe on a side branch)
    duplicate, ///< already in the tree, or already held
    orphan,    ///< held until its parent arrives
    future,    ///< held until the local clock reaches its timestamp
    invalid,   ///< refused: see rejection
};
std::string_view to_string(AddStatus s);

struct AddResult {
    AddStatus status = AddStatus::invalid;
    std::optional<Rejection> rejection;
    std::optional<HeadChange> head_change; ///< when this call moved the head
};

struct BlockTreeLimits {
    std::size_t max_orphans = 256;
    std::size_t max_future = 64;
};

/// Who a block came from, as the tree's caller numbers its peers (sync: the sending robot). The
/// tree keeps it with a block it holds until its time, and hands it back with it.
using BlockSource = std::uint32_t;

/// A held block the clock has reached, what adding it did, and who it came from.
struct Released {
    Hash hash{};
    Block block;
    BlockSource from = 0;
    AddResult result;
};

class BlockTree {
public:
    BlockTree(const Genesis& genesis, BlockTreeLimits limits = {});

    /// Adds a received or sealed block, from `from`, at local sim time `now`. Connects any held
    /// orphans that were waiting for it.
    [[nodiscard]] AddResult add(const HashedBlock& block, TimestampMs now, BlockSource from)
    {
        return add(block.hash(), block.block(), now, from);
    }
    /// The same for a block not hashed yet, from nobody in particular (a store's restore, tests).
    [[nodiscard]] AddResult add(const Block& block, TimestampMs now) { return add(HashedBlock(block), now, 0); }
    /// The clock moved: adds the held future blocks it has reached, oldest stamp first (then by
    /// hash), each with what adding it did and who it came from.
    std::vector<Released> on_time(TimestampMs now);

    const Genesis& genesis() const { return m_genesis; }
    const Hash& head_hash() const { return m_canonical.back(); }
    const Block& head() const { return entry(head_hash()).block; }
    BlockNumber height() const { return m_canonical.size() - 1; }
    std::uint64_t total_difficulty() const { return entry(head_hash()).total_difficulty; }
    const ChainState& head_state() const { return entry(head_hash()).state; }

    bool contains(const Hash& hash) const { return m_entries.count(hash) != 0; }
    /// Held as an orphan or a future block.
    bool holds(const Hash& hash) const;
    const Block* find(const Hash& hash) const;
    const ChainState* state_of(const Hash& hash) const;
    /// What each of the block's transactions did, in block order (reverts included).
    const std::vector<Receipt>* receipts_of(const Hash& hash) const;
    std::optional<std::uint64_t> total_difficulty_of(const Hash& hash) const;
    /// The canonical block at `number`, if the head is that high.
    std::optional<Hash> canonical(BlockNumber number) const;
    /// Sealers of `hash` and its ancestors, newest first, at most signer_limit − 1, genesis excluded.
    std::vector<Address> recent_sealers(const Hash& hash) const;

    /// Every block connected to the tree, in the order it was (so each after its parent), genesis
    /// excluded: what a node's block store appends (node/chain_files/block_store.hpp).
    const std::vector<Hash>& accepted() const { return m_accepted; }

    std::size_t size() const { return m_entries.size(); }
    std::size_t orphan_count() const { return m_orphans.size(); }
    std::size_t future_count() const { return m_future.size(); }

private:
    struct Entry {
        Block block;
        BlockNumber number = 0;
        std::uint64_t total_difficulty = 0;
        ChainState state;
        std::vector<Receipt> receipts;
    };
    struct Held {
        Block block;
        BlockSource from = 0;
        std::uint64_t arrival = 0; ///< insertion counter: the oldest is evicted first
    };

    const Entry& entry(const Hash& hash) const { return m_entries.at(hash); }
    AddResult add(const Hash& hash, const Block& block, TimestampMs now, BlockSource from);
    std::optional<Rejection> connect(const Hash& hash, const Block& block);
    void connect_orphans_of(const Hash& parent);
    void hold(std::map<Hash, Held>& pool, std::size_t limit, const Hash& hash, const Block& block, BlockSource from);
    bool better_than_head(const Hash& hash) const;
    void set_head(const Hash& hash);
    HeadChange change_between(const Hash& old_head, const Hash& new_head) const;

    Genesis m_genesis;
    BlockTreeLimits m_limits;
    std::map<Hash, Entry> m_entries;
    std::vector<Hash> m_canonical; ///< by number; back() is the head
    std::vector<Hash> m_accepted;  ///< connected blocks, in connection order
    std::map<Hash, Held> m_orphans;
    std::map<Hash, Held> m_future;
    std::uint64_t m_arrivals = 0;
};

} // namespace swarm::chain
