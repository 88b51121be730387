#pragma once
// The node's event log: one JSON line per tick in which anything happened. The text is a pure
// function of the step's report, so the multi-process run and swarm-sim write the same bytes.
#include "node/sync/sync_node.hpp"

#include <string>

namespace swarm::robot {

/// The line for `tick` (sim time `now_ms`), or "" when nothing happened. No trailing newline.
std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& report);

/// The last line a node writes: its final head.
std::string final_line(Tick tick, const chain::BlockTree& tree);

} // namespace swarm::robot
