#pragma once
// One robot's whole mind, pure: the behaviour controller and the chain node, stepped once per
// tick. Both the DDS node process and the in-process runner drive this same object, which is
// why their event logs can be byte-identical.
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/controller.hpp"
#include "node/sync/sync_node.hpp"

#include <string>
#include <vector>

namespace swarm::robot {

struct RobotStep {
    Actuation actuation;
    std::vector<sync::ChainMessage> outbox;
    std::string event_line; ///< "" when nothing happened
};

class RobotNode {
public:
    RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key);

    /// Tick `sensors.tick`: the chain messages delivered at its start, then the controller.
    RobotStep step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox);

    const sync::SyncNode& chain() const { return m_chain; }
    RobotId id() const { return m_id; }

private:
    RobotId m_id;
    chain::TimestampMs m_tick_ms;
    controller::Controller m_controller;
    sync::SyncNode m_chain;
};

} // namespace swarm::robot
