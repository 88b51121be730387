#pragma once
// The text the DDS adapter adds to a node's files: its own event-log lines (what only a wire can
// do: a barrier given up, a sample that was no chain message) and the traffic stats file. One
// function per line, each byte-for-byte what the run's readers (metrics, benchmarks) expect.
#include "common/robot_io.hpp"
#include "node/chain/types.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::node {

/// {"tick":T,"barrier_gave_up_on":[j,...]}: tick T went on without these senders' messages.
std::string barrier_gave_up_line(Tick tick, const std::vector<RobotId>& senders);

/// {"tick":T,"wire_dropped":{"reason":"R","count":C}}: samples on swarm/chain that were no chain
/// message, since the last tick.
std::string wire_dropped_line(Tick tick, std::string_view reason, std::uint64_t count);

/// {"tick":T,"restart":{"reloaded_blocks":N,"height":H,"head":"<hash>"}}: a restarted node
/// (issue 10) rejoins at tick T with the chain it restored from its block store. Only a restart
/// writes it, so a run without one keeps its bytes.
std::string restart_line(Tick tick, std::size_t reloaded_blocks, const chain::Hash& head, std::uint64_t height);

/// What a node sent over the wire in its run (DDS runs only: swarm-sim has no wire to measure).
struct TrafficStats {
    std::uint64_t ticks = 0; ///< the last tick stepped, plus one
    /// Actuation samples written: one when ready and one per tick stepped. A realtime node that
    /// falls behind steps the latest readings only, so this may be fewer than `ticks`.
    std::uint64_t actuations_out = 0;
    std::uint64_t chain_messages_out = 0;
    std::uint64_t chain_bytes_out = 0; ///< CDR payload bytes
    struct Restart {
        Tick tick = 0; ///< the tick it rejoined at
        std::uint64_t reloaded_blocks = 0;
    };
    std::optional<Restart> restart; ///< a restarted node's; counts above are this process's
    /// CPU seconds (user + system) of the whole process: when this robot stepped its first tick
    /// (start-up, discovery), and when its file was written. A process of several robots writes
    /// nearly the same figures in each robot's file, so a reader takes one per process. For test/bench/scale_bench.sh,
    /// which cannot sample a run that lasts a second from outside.
    double process_cpu_until_first_tick_s = 0;
    double process_cpu_s = 0;
};
/// {"ticks":..,"actuations_out":..,"chain_messages_out":..,"chain_bytes_out":..,"process_cpu_s":{"until_first_tick":..,
/// "total":..}}, and for a restarted node "restart":{"tick":..,"reloaded_blocks":..}; no trailing
/// newline.
std::string stats_json(const TrafficStats& stats);

} // namespace swarm::node
