#pragma once
// One robot's whole mind, pure: the behaviour controller and the chain node, stepped once per
// tick. Both the DDS node process and the in-process runner drive this same object, which is
// why their event logs can be byte-identical.
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/controller.hpp"
#include "node/sync/sync_node.hpp"

#include <optional>
#include <string>
#include <vector>

namespace swarm::robot {

struct RobotStep {
    Actuation actuation;
    std::vector<sync::ChainMessage> outbox;
    std::string event_line; ///< "" when nothing happened
};

/// What the robot's own chain head says about the first fire, as the controller sees it.
controller::GlbsView glbs_view(const chain::ChainState& head, const chain::Address& self);

class RobotNode {
public:
    RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key);

    /// Tick `sensors.tick`: the chain messages delivered at its start, then the controller on
    /// the resulting head; its requests become transactions, relayed from the next tick.
    RobotStep step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox);

    const sync::SyncNode& chain() const { return m_chain; }
    RobotId id() const { return m_id; }

private:
    RobotId m_id;
    chain::TimestampMs m_tick_ms;
    controller::Controller m_controller;
    sync::SyncNode m_chain;
    controller::GlbsView m_view;      ///< as of the previous tick
    std::optional<chain::TimestampMs> m_ready_ms; ///< the ready block's timestamp, previous tick
    Actuation m_last_actuation;
};

} // namespace swarm::robot
