#pragma once
// The text the DDS adapter adds to a node's files: its own event-log lines (what only a wire can
// do: a barrier given up, a sample that was no chain message) and the traffic stats file. One
// function per line, each byte-for-byte what the run's readers (metrics, benchmarks) expect.
#include "common/robot_io.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::node {

/// {"tick":T,"barrier_gave_up_on":[j,...]}: tick T went on without these senders' messages.
std::string barrier_gave_up_line(Tick tick, const std::vector<RobotId>& senders);

/// {"tick":T,"wire_dropped":{"reason":"R","count":C}}: samples on swarm/chain that were no chain
/// message, since the last tick.
std::string wire_dropped_line(Tick tick, std::string_view reason, std::uint64_t count);

/// What a node sent over the wire in its run (DDS runs only: swarm-sim has no wire to measure).
struct TrafficStats {
    std::uint64_t ticks = 0;
    std::uint64_t chain_messages_out = 0;
    std::uint64_t chain_bytes_out = 0; ///< CDR payload bytes
};
/// {"ticks":..,"chain_messages_out":..,"chain_bytes_out":..}, no trailing newline.
std::string stats_json(const TrafficStats& stats);

} // namespace swarm::node
