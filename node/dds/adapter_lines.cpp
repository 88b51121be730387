#include "node/dds/adapter_lines.hpp"

namespace swarm::node {

std::string barrier_gave_up_line(Tick tick, const std::vector<RobotId>& senders)
{
    std::string ids;
    for (auto r : senders)
        ids += (ids.empty() ? "" : ",") + std::to_string(r);
    return "{\"tick\":" + std::to_string(tick) + ",\"barrier_gave_up_on\":[" + ids + "]}";
}

std::string wire_dropped_line(Tick tick, std::string_view reason, std::uint64_t count)
{
    return "{\"tick\":" + std::to_string(tick) + ",\"wire_dropped\":{\"reason\":\"" + std::string(reason) +
           "\",\"count\":" + std::to_string(count) + "}}";
}

std::string stats_json(const TrafficStats& stats)
{
    return "{\"ticks\":" + std::to_string(stats.ticks) +
           ",\"chain_messages_out\":" + std::to_string(stats.chain_messages_out) +
           ",\"chain_bytes_out\":" + std::to_string(stats.chain_bytes_out) + "}";
}

} // namespace swarm::node
