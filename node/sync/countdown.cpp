#include "node/sync/countdown.hpp"

namespace swarm::sync {

void Countdowns::on(StepContext& c, RobotId from, const Countdown& m, StepReport& report)
{
    if (!verify(m, c.genesis))
        report.dropped.push_back({from, DropReason::invalid_countdown, {}});
    else
        m_received.emplace_back(from, m); // the trigger's to judge (RobotNode)
}

} // namespace swarm::sync
