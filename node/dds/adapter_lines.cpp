#include "node/dds/adapter_lines.hpp"

#include "common/json.hpp"
#include "node/robot/event_fields.hpp"

#include <cmath>

namespace swarm::node {

namespace f = robot::fields;

std::string barrier_gave_up_line(Tick tick, const std::vector<RobotId>& senders)
{
    JsonWriter w;
    w.begin_object().key(f::tick).value(tick).key(f::barrier_gave_up_on).array(senders).end_object();
    return w.str();
}

std::string wire_dropped_line(Tick tick, std::string_view reason, std::uint64_t count)
{
    JsonWriter w;
    w.begin_object().key(f::tick).value(tick).key(f::wire_dropped).begin_object();
    w.key(f::reason).value(reason).key(f::count).value(count).end_object().end_object();
    return w.str();
}

std::string restart_line(Tick tick, std::size_t reloaded_blocks, const chain::Hash& head, std::uint64_t height)
{
    JsonWriter w;
    w.begin_object().key(f::tick).value(tick).key(f::restart).begin_object();
    w.key(f::reloaded_blocks).value(static_cast<std::uint64_t>(reloaded_blocks));
    w.key(f::height).value(height).key(f::head).value(chain::to_hex(head)).end_object().end_object();
    return w.str();
}

std::string stats_json(const TrafficStats& stats)
{
    JsonWriter w;
    w.begin_object().key("ticks").value(stats.ticks);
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
