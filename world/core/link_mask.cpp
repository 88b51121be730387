#include "world/core/link_mask.hpp"

#include <algorithm>

namespace swarm::world {

namespace {

void insert_sorted(std::vector<RobotId>& list, RobotId id)
{
    const auto at = std::lower_bound(list.begin(), list.end(), id);
    if (at == list.end() || *at != id)
        list.insert(at, id);
}

} // namespace

bool LinkMask::linked(RobotId a, RobotId b) const
{
    if (a >= m_adjacency.size())
        return false;
    const auto& list = m_adjacency[a];
    return std::binary_search(list.begin(), list.end(), b);
}

void LinkMask::link(RobotId a, RobotId b)
{
    if (a == b)
        return;
    insert_sorted(m_adjacency.at(a), b);
    insert_sorted(m_adjacency.at(b), a);
}

} // namespace swarm::world
