#include "node/controller/navigator.hpp"

#include "node/controller/avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::controller {

namespace {

// About half a second of straight driving: at cruise speed that is 5 cm, more than a body
// radius, enough to slide past the obstacle's edge.
constexpr double escape_duration = 0.5; // s

constexpr double two_pi = 2.0 * std::numbers::pi;

} // namespace

Navigator::Params Navigator::params_from(const ScenarioConfig& config)
{
    Params p;
    p.cruise_speed = config.robot.cruise_speed;
    p.max_wheel_speed = config.robot.max_wheel_speed;
    p.wheel_base = config.robot.wheel_base;
    p.tick = config.clock.tick;
    p.avoid_threshold = config.random_walk.avoid_threshold;
    p.escape_ticks = static_cast<Tick>(std::llround(escape_duration / config.clock.tick));
    for (std::size_t i = 0; i < proximity_sensor_count; ++i)
        p.proximity_angles[i] = deg_to_rad(config.robot.proximity_angles_deg[i]);
    p.search_speed = 0.75 * config.robot.cruise_speed;
    return p;
}

Navigator::Navigator(const Params& params) : m_params(params) {}

void Navigator::reset()
{
    m_state = State::steer;
    m_ticks_left = 0;
    m_turn_left = true;
    m_searching = false;
    m_spiral_start = 0.0;
    m_spiral_angle = 0.0;
}

WheelSpeeds Navigator::step(const Pose& pose, const Vec2& target,
                            const std::array<double, proximity_sensor_count>& proximity)
{
    // The search's clock runs while the robot avoids, so what it follows moves on past a blocked
    // stretch of the spiral.
    const Vec2 goal = search_point(pose, target);
    const double v = m_params.cruise_speed;
    const auto obstacle = front_obstacle(proximity, m_params.proximity_angles);
    if (obstacle.nearest > m_params.avoid_threshold) {
        if (m_state != State::avoid) {
            m_state = State::avoid;
            // Keep turning the same way until clear, or the robot dithers. A head-on tie turns
            // left: no randomness needed, and two robots meeting head-on then part.
            m_turn_left = obstacle.push_left >= 0.0;
        }
        return m_turn_left ? WheelSpeeds{-v, v} : WheelSpeeds{v, -v};
    }
    if (m_state == State::avoid) {
        m_state = State::escape;
        m_ticks_left = m_params.escape_ticks;
    }
    if (m_state == State::escape) {
        if (m_ticks_left > 0) {
            --m_ticks_left;
            return WheelSpeeds{v, v};
        }
        m_state = State::steer;
    }
    return steer(pose, goal);
}

double Navigator::spiral_radius(double angle) const
{
    // Archimedean: the radius grows by search_pitch per turn from search_start.
    return m_params.search_start + m_params.search_pitch * (angle - m_spiral_start) / two_pi;
}

Vec2 Navigator::on_spiral(const Vec2& centre, double angle) const
{
    return centre + spiral_radius(angle) * Vec2{std::cos(angle), std::sin(angle)};
}

void Navigator::start_spiral(const Pose& pose, const Vec2& centre)
{
    // Start where the robot is around the point, so it drives on without turning back.
    const Vec2 from = pose.position() - centre;
    m_spiral_start = from.norm() > 0.0 ? std::atan2(from.y(), from.x()) : pose.theta;
    m_spiral_angle = m_spiral_start;
}

Vec2 Navigator::search_point(const Pose& pose, const Vec2& target)
{
    const double distance = (target - pose.position()).norm();
    // A target far away again is a new one (the head now names another reporter's point) or the
    // robot was pushed off: aim at it first.
    if (m_searching && distance > 2.0 * m_params.search_radius)
        m_searching = false;
    if (!m_searching) {
        if (distance > m_params.search_start)
            return target;
        m_searching = true;
        start_spiral(pose, target);
    }
    // Counter-clockwise at search_speed, and never closer to the robot than the lookahead.
    m_spiral_angle += m_params.search_speed * m_params.tick / spiral_radius(m_spiral_angle);
    for (int k = 0; k < 64 && (on_spiral(target, m_spiral_angle) - pose.position()).norm() < m_params.lookahead; ++k)
        m_spiral_angle += 0.25 * m_params.lookahead / spiral_radius(m_spiral_angle);
    if (spiral_radius(m_spiral_angle) > m_params.search_radius)
        start_spiral(pose, target);
    return on_spiral(target, m_spiral_angle);
}

WheelSpeeds Navigator::steer(const Pose& pose, const Vec2& target) const
{
    const double v = m_params.cruise_speed;
    const Vec2 to_target = target - pose.position();
    const double error = wrap_angle(std::atan2(to_target.y(), to_target.x()) - pose.theta);
    if (std::abs(error) > m_params.turn_in_place_error)
        return error > 0.0 ? WheelSpeeds{-v, v} : WheelSpeeds{v, -v};

    // Slow down while the heading is off, so the robot curves onto the line instead of circling.
    const double forward = v * std::cos(error);
    const double half_difference = m_params.heading_gain * error * m_params.wheel_base / 2.0;
    WheelSpeeds w{forward - half_difference, forward + half_difference};
    // Scale both wheels rather than clamp one: the world would clamp, and change the curvature.
    const double top = std::max(std::abs(w.left), std::abs(w.right));
    if (top > m_params.max_wheel_speed) {
        w.left *= m_params.max_wheel_speed / top;
        w.right *= m_params.max_wheel_speed / top;
    }
    return w;
}

} // namespace swarm::controller
