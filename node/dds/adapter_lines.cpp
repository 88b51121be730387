#include "node/dds/adapter_lines.hpp"

#include "common/json.hpp"
#include "node/robot/event_record.hpp"

#include <cmath>

namespace swarm::node {

namespace f = robot::fields;

std::string barrier_gave_up_line(Tick tick, const std::vector<RobotId>& senders)
{
    robot::EventRecord line;
    line.tick = tick;
    for (const RobotId id : senders)
        line.barrier_gave_up_on.push_back({id});
    return record::encode(line);
}

std::string wire_dropped_line(Tick tick, std::string_view reason, std::uint64_t count)
{
    robot::EventRecord line;
    line.tick = tick;
    line.wire_dropped = robot::WireDroppedRecord{std::string(reason), count};
    return record::encode(line);
}

std::string restart_line(Tick tick, std::size_t reloaded_blocks, const chain::Hash& head, std::uint64_t height)
{
    robot::EventRecord line;
    line.tick = tick;
    line.restart = robot::RestartRecord{reloaded_blocks, height, {chain::to_hex(head)}};
    return record::encode(line);
}

std::string stats_json(const TrafficStats& stats)
{
    JsonWriter w;
    w.begin_object().key("ticks").value(stats.ticks);
    w.key("actuations_out").value(stats.actuations_out);
    w.key("chain_messages_out").value(stats.chain_messages_out);
    w.key("chain_bytes_out").value(stats.chain_bytes_out);
    w.key("process_cpu_s")
        .begin_object()
        .key("until_first_tick")
        .value(std::round(stats.process_cpu_until_first_tick_s * 1000) / 1000);
    w.key("total").value(std::round(stats.process_cpu_s * 1000) / 1000).end_object();
    if (stats.restart) {
        w.key(f::restart).begin_object().key(f::tick).value(stats.restart->tick);
        w.key(f::reloaded_blocks).value(stats.restart->reloaded_blocks).end_object();
    }
    w.end_object();
    return w.str();
}

} // namespace swarm::node
