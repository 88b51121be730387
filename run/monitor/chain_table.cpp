#include "run/monitor/chain_table.hpp"

#include "node/chain/block.hpp"
#include "node/dds/chain_convert.hpp"

#include <algorithm>
#include <cstdio>
#include <variant>

namespace swarm::monitor {

void ChainTable::on_world(const swarm_msgs::WorldState& world)
{
    m_tick = world.tick();
    for (const auto& r : world.robots())
        m_robots[r.id()].behaviour = r.alive() ? std::string(to_string(static_cast<Behaviour>(r.behaviour()))) : "dead";
}

void ChainTable::on_links(const swarm_msgs::Links& links)
{
    for (auto& [id, robot] : m_robots)
        robot.neighbours.clear();
    for (const auto& a : links.adjacency())
        m_robots[a.robot_id()].neighbours = a.neighbours();
}

void ChainTable::saw_block(Robot& robot, std::uint64_t number, const std::string& hash)
{
    robot.blocks_at[number].insert(hash);
    m_blocks_at[number].insert(hash);
}

void ChainTable::on_chain(const swarm_msgs::ChainMessage& message)
{
    ++m_messages;
    const auto decoded = node::from_msg(message);
    if (!decoded) {
        ++m_malformed;
        return;
    }
    Robot& sender = m_robots[message.sender()];
    const auto& payload = decoded.value().payload;
    if (const auto* status = std::get_if<sync::Status>(&payload)) {
        sender.heard = true;
        sender.height = status->height;
        sender.head = chain::to_hex(status->head);
        saw_block(sender, status->height, sender.head);
    } else if (const auto* block = std::get_if<sync::NewBlock>(&payload)) {
        saw_block(sender, block->block.header.number, chain::to_hex(chain::block_hash(block->block)));
    } else if (const auto* blocks = std::get_if<sync::Blocks>(&payload)) {
        for (const auto& b : blocks->blocks)
            saw_block(sender, b.header.number, chain::to_hex(chain::block_hash(b)));
    }
}

namespace {

std::size_t forks(const std::map<std::uint64_t, std::set<std::string>>& blocks_at)
{
    return static_cast<std::size_t>(
        std::count_if(blocks_at.begin(), blocks_at.end(), [](const auto& h) { return h.second.size() > 1; }));
}

} // namespace

std::string ChainTable::render() const
{
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "tick %llu\n%5s  %-17s %6s  %-8s  %-5s  %s\n",
                  static_cast<unsigned long long>(m_tick), "robot", "behaviour", "height", "head", "forks",
                  "neighbours");
    out += line;
    for (const auto& [id, r] : m_robots) {
        std::string neighbours;
        for (const auto n : r.neighbours)
            neighbours += (neighbours.empty() ? "" : ",") + std::to_string(n);
        const std::string height = r.heard ? std::to_string(r.height) : "-";
        const std::string head = r.heard ? r.head.substr(0, 8) : "-";
        std::snprintf(line, sizeof line, "%5u  %-17s %6s  %-8s  %5zu  %s\n", id, r.behaviour.c_str(), height.c_str(),
                      head.c_str(), forks(r.blocks_at), neighbours.empty() ? "-" : neighbours.c_str());
        out += line;
    }
    std::snprintf(
        line, sizeof line, "swarm: %zu heights with two blocks or more, %llu chain messages (%llu malformed)\n",
        forks(m_blocks_at), static_cast<unsigned long long>(m_messages), static_cast<unsigned long long>(m_malformed));
    out += line;
    return out;
}

std::map<std::uint32_t, std::uint64_t> ChainTable::heights() const
{
    std::map<std::uint32_t, std::uint64_t> out;
    for (const auto& [id, robot] : m_robots)
        if (robot.heard)
            out[id] = robot.height;
    return out;
}

} // namespace swarm::monitor
