#pragma once
#include "common/robot_io.hpp"

#include <vector>

namespace swarm::world {

/// Who can talk to whom in one tick: symmetric adjacency lists, each sorted by id.
class LinkMask {
public:
    LinkMask() = default;
    explicit LinkMask(std::size_t robots) : m_adjacency(robots) {}

    std::size_t size() const { return m_adjacency.size(); }
    const std::vector<RobotId>& neighbours(RobotId id) const { return m_adjacency.at(id); }
    bool linked(RobotId a, RobotId b) const;
    /// Adds the undirected link a–b (a != b); keeps lists sorted and free of duplicates.
    void link(RobotId a, RobotId b);
    friend bool operator==(const LinkMask&, const LinkMask&) = default;

private:
    std::vector<std::vector<RobotId>> m_adjacency;
};

} // namespace swarm::world
