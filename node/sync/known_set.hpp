#pragma once
// What one peer is known to have: a bounded first-in-first-out set of block and transaction
// hashes. geth keeps the same per peer (eth/protocols/eth/peer.go: knownBlocks, knownTxs, a
// bounded set each) so that a node never relays a block or transaction back to a peer that sent
// it or was sent it; the bound keeps memory flat on long runs at the cost of, rarely, one
// redundant relay of a very old hash.
#include "node/chain/types.hpp"

#include <cstddef>
#include <deque>
#include <set>

namespace swarm::sync {

/// A set of at most `capacity` hashes; inserting into a full set forgets the oldest insertion.
class KnownSet {
public:
    explicit KnownSet(std::size_t capacity = 0) : m_capacity(capacity) {}

    bool contains(const chain::Hash& hash) const { return m_hashes.count(hash) != 0; }
    /// Remembers `hash`; a hash already known keeps its place in the eviction order.
    void insert(const chain::Hash& hash);
    std::size_t size() const { return m_order.size(); }
    std::size_t capacity() const { return m_capacity; }

private:
    std::size_t m_capacity;
    std::deque<chain::Hash> m_order; // oldest first
    std::set<chain::Hash> m_hashes;
};

} // namespace swarm::sync
