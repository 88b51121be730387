#include "node/chain/tx_pool.hpp"

namespace swarm::chain {

std::string_view to_string(PoolError e)
{
    switch (e) {
    case PoolError::duplicate: return "duplicate";
    case PoolError::stale_nonce: return "stale_nonce";
    case PoolError::sender_full: return "sender_full";
    case PoolError::pool_full: return "pool_full";
    }
    return "unknown";
}

std::optional<PoolError> TxPool::add(const Transaction& tx, const ChainState& head)
{
    if (tx.nonce < head.nonce(tx.from))
        return PoolError::stale_nonce;
    auto& queue = m_by_sender[tx.from];
    if (queue.count(tx.nonce)) {
        // The first transaction seen for a nonce stays: a sender never signs two (a robot
        // increments its nonce), so a second one is a duplicate relay.
        return PoolError::duplicate;
    }
    if (queue.size() >= m_limits.max_per_sender) {
        if (queue.empty())
            m_by_sender.erase(tx.from);
        return PoolError::sender_full;
    }
    if (m_size >= m_limits.max_total) {
        if (queue.empty())
            m_by_sender.erase(tx.from);
        return PoolError::pool_full;
    }
    queue.emplace(tx.nonce, tx);
    ++m_size;
    return std::nullopt;
}

std::vector<Transaction> TxPool::executable(const ChainState& head, std::size_t max) const
{
    std::vector<Transaction> out;
    for (const auto& [from, queue] : m_by_sender) {
        std::uint64_t next = head.nonce(from);
        for (auto it = queue.find(next); it != queue.end() && it->first == next && out.size() < max; ++it, ++next)
            out.push_back(it->second);
        if (out.size() >= max)
            break;
    }
    return out;
}

void TxPool::on_head_change(const std::vector<Transaction>& abandoned, const ChainState& head)
{
    // Best effort, as geth's reorg reinjection: one the new head also includes is stale, one
    // still waiting is a duplicate, and one that no longer fits is dropped like any other.
    for (const auto& tx : abandoned)
        (void)add(tx, head);
    prune(head);
}

bool TxPool::contains(const Address& from, std::uint64_t nonce) const
{
    const auto it = m_by_sender.find(from);
    return it != m_by_sender.end() && it->second.count(nonce) != 0;
}

std::vector<Transaction> TxPool::pending(const Address& from) const
{
    std::vector<Transaction> out;
    if (const auto it = m_by_sender.find(from); it != m_by_sender.end())
        for (const auto& [nonce, tx] : it->second)
            out.push_back(tx);
    return out;
}

void TxPool::prune(const ChainState& head)
{
    for (auto it = m_by_sender.begin(); it != m_by_sender.end();) {
        auto& queue = it->second;
        const auto keep_from = queue.lower_bound(head.nonce(it->first));
        m_size -= static_cast<std::size_t>(std::distance(queue.begin(), keep_from));
        queue.erase(queue.begin(), keep_from);
        it = queue.empty() ? m_by_sender.erase(it) : std::next(it);
    }
}

} // namespace swarm::chain
