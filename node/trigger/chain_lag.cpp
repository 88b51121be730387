#include "node/trigger/chain_lag.hpp"

#include <algorithm>

namespace swarm::trigger {

ChainLag::ChainLag(Params params) : m_params(params) {}

template <class Lag> void ChainLag::take(const chain::BlockTree& tree, Lag lag)
{
    const chain::BlockNumber head = tree.height();
    const chain::BlockNumber lowest = head >= m_params.window ? head - m_params.window + 1 : 1; // block 0 is given
    // A reorg onto a shorter chain leaves heights above the head: they are taken anew when reached.
    m_heights.erase(m_heights.upper_bound(head), m_heights.end());
    m_heights.erase(m_heights.begin(), m_heights.lower_bound(lowest));
    // Walking down from the head, the first height that holds the block it held is where the
    // head's chain joins the one of the last step: every height below is unchanged too.
    for (chain::BlockNumber n = head; n >= lowest && n > 0; --n) {
        const auto hash = tree.canonical(n);
        if (!hash)
            break;
        auto it = m_heights.find(n);
        if (it != m_heights.end() && it->second.hash == *hash)
            break;
        const chain::Block* block = tree.find(*hash);
        m_heights[n] = Held{*hash, block ? lag(block->header.timestamp) : 0};
    }
}

void ChainLag::step(const chain::BlockTree& tree, chain::TimestampMs now_ms)
{
    take(tree, [&](chain::TimestampMs stamp) { return now_ms > stamp ? now_ms - stamp : 0; });
}

void ChainLag::restore(const chain::BlockTree& tree)
{
    take(tree, [](chain::TimestampMs) { return chain::TimestampMs{0}; });
}

chain::TimestampMs ChainLag::lag_ms() const
{
    chain::TimestampMs most = 0;
    for (const auto& [height, held] : m_heights)
        most = std::max(most, held.lag_ms);
    return most;
}

chain::TimestampMs ChainLag::proposal_ms() const { return m_params.period_ms + 2 * lag_ms(); }

} // namespace swarm::trigger
