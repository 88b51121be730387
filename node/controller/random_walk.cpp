#include "node/controller/random_walk.hpp"

#include <cmath>

namespace swarm::controller {

namespace {

Tick to_ticks(double seconds, double tick) { return static_cast<Tick>(std::llround(seconds / tick)); }

} // namespace

RandomWalk::Params RandomWalk::params_from(const ScenarioConfig& config)
{
    Params p;
    p.cruise_speed = config.robot.cruise_speed;
    p.mean_leg_ticks = to_ticks(config.random_walk.mean_leg, config.clock.tick);
    p.max_turn_ticks = to_ticks(config.random_walk.max_turn, config.clock.tick);
    p.avoid_threshold = config.random_walk.avoid_threshold;
    for (std::size_t i = 0; i < proximity_sensor_count; ++i)
        p.proximity_angles[i] = deg_to_rad(config.robot.proximity_angles_deg[i]);
    return p;
}

RandomWalk::RandomWalk(const Params& params, Rng rng) : m_params(params), m_rng(rng) { start_leg(); }

void RandomWalk::start_leg()
{
    m_state = State::straight;
    m_ticks_left = static_cast<Tick>(std::llround(m_rng.exponential(static_cast<double>(m_params.mean_leg_ticks))));
}

void RandomWalk::start_turn()
{
    m_state = State::turn;
    m_turn_left = m_rng.coin();
    m_ticks_left = m_rng.below(m_params.max_turn_ticks + 1);
}

WheelSpeeds RandomWalk::step(const std::array<double, proximity_sensor_count>& proximity, const FrontObstacle& also)
{
    const auto obstacle = combine(front_obstacle(proximity, m_params.proximity_angles), also);
    const double v = m_params.cruise_speed;
    if (obstacle.nearest > m_params.avoid_threshold) {
        if (m_state != State::avoid) {
            m_state = State::avoid;
            // Keep turning the same way until clear, or the robot dithers in corners.
            m_turn_left = obstacle.push_left > 0.0 || (obstacle.push_left == 0.0 && m_rng.coin());
        }
        return m_turn_left ? WheelSpeeds{-v, v} : WheelSpeeds{v, -v};
    }
    if (m_state == State::avoid)
        start_leg();

    if (m_ticks_left == 0) {
        if (m_state == State::straight)
            start_turn();
        else
            start_leg();
    }
    if (m_ticks_left > 0)
        --m_ticks_left;
    if (m_state == State::turn)
        return m_turn_left ? WheelSpeeds{-v, v} : WheelSpeeds{v, -v};
    return WheelSpeeds{v, v};
}

} // namespace swarm::controller
