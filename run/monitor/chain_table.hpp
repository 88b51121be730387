#pragma once
// swarm-monitor chain: what the wire says about each robot's chain. A robot's head is the one its
// last status beacon announced; a fork is a height at which two different blocks went over the
// wire (anyone's), and a robot's own forks are the heights at which it announced or relayed two.
// Pure: fed with decoded samples, rendered as a text table.
#include "Swarm.h"
#include "common/robot_io.hpp"

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace swarm::monitor {

class ChainTable {
public:
    void on_world(const swarm_msgs::WorldState& world);
    void on_links(const swarm_msgs::Links& links);
    /// A message that is not a chain message (a bad kind or count) is counted, not shown.
    void on_chain(const swarm_msgs::ChainMessage& message);

    /// One row per robot: robot, behaviour, head height, head hash (8 hex digits), neighbours,
    /// forks; then a line for the swarm.
    std::string render() const;
    /// Each heard robot's head height.
    std::map<std::uint32_t, std::uint64_t> heights() const;
    std::uint64_t tick() const { return m_tick; }

private:
    struct Robot {
        std::string behaviour = "?";
        bool heard = false; ///< a status beacon from it was seen
        std::uint64_t height = 0;
        std::string head;
        std::vector<std::uint32_t> neighbours;
        std::map<std::uint64_t, std::set<std::string>> blocks_at; ///< its announced and relayed blocks
    };
    void saw_block(Robot& robot, std::uint64_t number, const std::string& hash);
    std::map<std::uint32_t, Robot> m_robots;
    std::map<std::uint64_t, std::set<std::string>> m_blocks_at; ///< every block seen, by height
    std::uint64_t m_tick = 0;
    std::uint64_t m_messages = 0;
    std::uint64_t m_malformed = 0;
};

} // namespace swarm::monitor
