#include "node/robot/robot_node.hpp"

#include "node/robot/event_log.hpp"

#include <cmath>

namespace swarm::robot {

namespace {

sync::SyncParams sync_params(const ScenarioConfig& config)
{
    sync::SyncParams p;
    if (config.chain.seal_until > 0.0)
        p.seal_until = static_cast<chain::TimestampMs>(std::llround(config.chain.seal_until * 1000.0));
    return p;
}

} // namespace

RobotNode::RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key)
    : m_id(id), m_tick_ms(static_cast<chain::TimestampMs>(std::llround(config.clock.tick * 1000.0))),
      m_controller(config, id),
      m_chain(genesis, id, static_cast<std::size_t>(config.swarm.robots), std::move(key),
              Rng(config.seed, rng_stream::sealer_base + id), sync_params(config))
{
}

RobotStep RobotNode::step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox)
{
    // The range-and-bearing neighbours are exactly this robot's links of this tick.
    std::vector<RobotId> neighbours;
    neighbours.reserve(sensors.neighbours.size());
    for (const auto& n : sensors.neighbours)
        neighbours.push_back(n.id);

    const chain::TimestampMs now = sensors.tick * m_tick_ms;
    sync::StepReport report;
    RobotStep out;
    out.outbox = m_chain.step(sensors.tick, now, neighbours, std::move(inbox), report);
    out.actuation = m_controller.step(sensors);
    out.event_line = event_line(sensors.tick, now, report);
    return out;
}

} // namespace swarm::robot
