#pragma once
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/random_walk.hpp"

namespace swarm::controller {

/// One robot's behaviour FSM: sensor readings in, actuation out, once per tick. For now the robot
/// only explores (detect fire); the fire scenario's behaviours extend this switch.
class Controller {
public:
    Controller(const ScenarioConfig& config, RobotId id);

    Actuation step(const SensorReadings& readings);
    Behaviour behaviour() const { return m_behaviour; }

private:
    RobotId m_id;
    Behaviour m_behaviour = Behaviour::detect_fire;
    RandomWalk m_walk;
};

} // namespace swarm::controller
