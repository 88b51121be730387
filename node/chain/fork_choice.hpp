#pragma once
// Clique's fork choice, the one rule for which of two heads a robot follows, and by which the
// tools name the swarm's best head. Written once: the tree picks its head by it, a peer's status
// is compared by it, and swarm-sim's outcome and swarm-metrics read final heads by it.
#include "node/chain/types.hpp"

#include <cstdint>

namespace swarm::chain {

/// What fork choice ranks a head by. `HashT` is the hash's bytes, or their lowercase hex of one
/// length (a log's final line), which orders as the bytes do.
template <class HashT> struct HeadRank {
    std::uint64_t total_difficulty = 0;
    BlockNumber height = 0;
    HashT hash;
};

/// Whether head `a` wins over head `b`: the higher total difficulty (more blocks sealed in
/// turn); then the lower height (the same difficulty in fewer blocks); then the lower hash, a
/// deterministic stand-in for geth's coin flip.
template <class HashT> [[nodiscard]] bool better_head(const HeadRank<HashT>& a, const HeadRank<HashT>& b)
{
    if (a.total_difficulty != b.total_difficulty)
        return a.total_difficulty > b.total_difficulty;
    if (a.height != b.height)
        return a.height < b.height;
    return a.hash < b.hash;
}

} // namespace swarm::chain
