#pragma once
// The local trigger's countdown (issue 14) as carried by the chain node: a countdown is admitted
// like every message, its signatures checked here, and handed to node/trigger, which judges it.
#include "node/sync/countdown_messages.hpp"
#include "node/sync/protocol.hpp"
#include "node/sync/step_report.hpp"

#include <utility>
#include <vector>

namespace swarm::sync {

class Countdowns {
public:
    void on(StepContext& c, RobotId from, const Countdown& m, StepReport& report);

    /// A new step: the last one's countdowns are gone.
    void clear() { m_received.clear(); }
    /// The countdowns the last step delivered whose signatures check, by sender, in processing order.
    const std::vector<std::pair<RobotId, Countdown>>& received() const { return m_received; }

private:
    std::vector<std::pair<RobotId, Countdown>> m_received;
};

} // namespace swarm::sync
