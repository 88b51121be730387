#pragma once
// The node's event log: one JSON line per tick in which anything happened. The text is a pure
// function of the step's report, so the multi-process run and swarm-sim write the same bytes.
#include "node/sync/sync_node.hpp"

#include <optional>
#include <string>
#include <vector>

namespace swarm::robot {

/// What the robot (rather than its chain node) did in a tick.
struct RobotEvents {
    std::vector<std::string> requests;  ///< transactions the controller asked for ("report_fire", ...)
    std::vector<std::string> glbs;      ///< GLBS facts that became true on the robot's head
    std::vector<std::string> glbs_lost; ///< facts a reorg took away
    std::optional<chain::TimestampMs> ready_ms;   ///< the ready block's timestamp, when it changed
    std::optional<chain::TimestampMs> trigger_ms; ///< the trigger time, with ready_ms
    std::optional<Behaviour> behaviour; ///< the behaviour, when it changed
    std::optional<bool> water;          ///< the water, when it changed
    bool empty() const
    {
        return requests.empty() && glbs.empty() && glbs_lost.empty() && !ready_ms && !behaviour && !water;
    }
};

/// The line for `tick` (sim time `now_ms`), or "" when nothing happened. No trailing newline.
std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& report,
                       const RobotEvents& robot = {});

/// The last line a node writes: its final head.
std::string final_line(Tick tick, const chain::BlockTree& tree);

} // namespace swarm::robot
