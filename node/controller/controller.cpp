#include "node/controller/controller.hpp"

namespace swarm::controller {

Controller::Controller(const ScenarioConfig& config, RobotId id)
    : m_id(id), m_walk(RandomWalk::params_from(config), Rng(config.seed, rng_stream::controller_base + id))
{
}

Actuation Controller::step(const SensorReadings& readings)
{
    Actuation out;
    switch (m_behaviour) {
    case Behaviour::detect_fire:
    default: {
        const auto wheels = m_walk.step(readings.proximity);
        out.left_speed = wheels.left;
        out.right_speed = wheels.right;
        break;
    }
    }
    out.behaviour = m_behaviour;
    return out;
}

} // namespace swarm::controller
