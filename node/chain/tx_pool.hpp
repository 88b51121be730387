#pragma once
// Transactions waiting for a block: per sender in nonce order, deduplicated, bounded.
#include "node/chain/chain_state.hpp"
#include "node/chain/transaction.hpp"

#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::chain {

enum class PoolError {
    duplicate,   ///< this sender's nonce is already waiting
    stale_nonce, ///< below the head state's nonce: already included
    sender_full, ///< too many waiting from this sender
    pool_full,   ///< too many waiting in all
};
std::string_view to_string(PoolError e);

struct TxPoolLimits {
    std::size_t max_total = 4096;
    std::size_t max_per_sender = 64;
};

class TxPool {
public:
    explicit TxPool(TxPoolLimits limits = {}) : m_limits(limits) {}

    /// Adds a transaction that passed check(). `head` is the state of the current head.
    /// Returns why it was not added, if it was not.
    [[nodiscard]] std::optional<PoolError> add(const Transaction& tx, const ChainState& head);

    /// What a sealer on `head` can include, in order: each sender's transactions with
    /// consecutive nonces from head.nonce(sender), senders in address order.
    std::vector<Transaction> executable(const ChainState& head, std::size_t max) const;

    /// The head changed: return the abandoned transactions of a reorg, then drop everything
    /// the new head has included.
    void on_head_change(const std::vector<Transaction>& abandoned, const ChainState& head);

    std::size_t size() const { return m_size; }
    bool contains(const Address& from, std::uint64_t nonce) const;
    /// `from`'s waiting transactions, in nonce order.
    std::vector<Transaction> pending(const Address& from) const;

private:
    void prune(const ChainState& head);

    TxPoolLimits m_limits;
    std::map<Address, std::map<std::uint64_t, Transaction>> m_by_sender;
    std::size_t m_size = 0;
};

} // namespace swarm::chain
