#include "node/sync/known_set.hpp"

namespace swarm::sync {

void KnownSet::insert(const chain::Hash& hash)
{
    if (m_capacity == 0 || !m_hashes.insert(hash).second)
        return;
    m_order.push_back(hash);
    if (m_order.size() > m_capacity) {
        m_hashes.erase(m_order.front());
        m_order.pop_front();
    }
}

} // namespace swarm::sync
