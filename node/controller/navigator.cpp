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
    p.search_when_blocked = config.fire.diameter / 2.0;
    p.search_radius = config.fire.diameter;
    p.reachable_half_side = config.arena.side() / 2.0 - config.robot.body_radius - config.robot.proximity_range;
    return p;
}

Navigator::Navigator(const Params& params) : m_params(params) {}

void Navigator::reset()
{
    m_state = State::steer;
    m_ticks_left = 0;
    m_turn_left = true;
    m_searching = false;
    m_spiral_angle = 0.0;
    m_spiral_radius = 0.0;
    m_spiral_direction = 1.0;
}

WheelSpeeds Navigator::step(const Pose& pose, const Vec2& target,
                            const std::array<double, proximity_sensor_count>& proximity)
{
    const auto obstacle = front_obstacle(proximity, m_params.proximity_angles);
    const bool blocked = obstacle.nearest > m_params.avoid_threshold;
    // The search's clock runs while the robot avoids, so what it follows moves on past a blocked
    // stretch of the spiral.
    const Vec2 goal = search_point(pose, target, blocked);
    const double v = m_params.cruise_speed;
    if (blocked) {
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

void Navigator::start_spiral(const Pose& pose, const Vec2& centre, double radius)
{
    // Start at the robot's bearing around the point, so it drives on without turning back.
    const Vec2 from = pose.position() - centre;
    m_spiral_angle = from.norm() > 0.0 ? std::atan2(from.y(), from.x()) : pose.theta;
    m_spiral_radius = radius;
}

Vec2 Navigator::on_spiral(const Vec2& centre) const
{
    return centre + m_spiral_radius * Vec2{std::cos(m_spiral_angle), std::sin(m_spiral_angle)};
}

void Navigator::advance_spiral(double arc)
{
    // Archimedean: the radius grows by search_pitch per turn travelled, whichever way round.
    const double angle = arc / std::max(m_spiral_radius, m_params.lookahead);
    m_spiral_angle = wrap_angle(m_spiral_angle + m_spiral_direction * angle);
    m_spiral_radius += m_params.search_pitch * angle / two_pi;
}

bool Navigator::reachable(const Vec2& q) const
{
    return std::abs(q.x()) <= m_params.reachable_half_side && std::abs(q.y()) <= m_params.reachable_half_side;
}

Vec2 Navigator::search_point(const Pose& pose, const Vec2& target, bool blocked)
{
    const double distance = (target - pose.position()).norm();
    // A target far away again is a new one (the head now names another reporter's point) or the
    // robot was pushed off: aim at it first.
    if (m_searching && distance > 2.0 * m_params.search_radius)
        m_searching = false;
    if (!m_searching) {
        // Robots already at the fire stand around the point: one in the way that close means the
        // point is taken, and the search starts from where the robot is.
        const bool taken = blocked && distance <= m_params.search_when_blocked;
        if (distance > m_params.search_start && !taken)
            return target;
        m_searching = true;
        start_spiral(pose, target, std::max(distance, m_params.search_start));
    }
    // The followed point moves on at search_speed and stays at least a lookahead ahead of the
    // robot. It never goes where the walls keep the robot from following (steering at a point
    // behind a wall, the robot would slide along the wall away from the fire): there it turns
    // back, and the spiral sweeps the side of the point that the walls leave open.
    const double step = 0.25 * m_params.lookahead;
    // A whole turn of the widest spiral.
    const int max_steps = static_cast<int>(std::ceil(two_pi * m_params.search_radius / step));
    const double previous_angle = m_spiral_angle, previous_radius = m_spiral_radius;
    advance_spiral(m_params.search_speed * m_params.tick);
    bool turned = false;
    for (int k = 0; k < max_steps; ++k) {
        if (m_spiral_radius > m_params.search_radius)
            start_spiral(pose, target, m_params.search_start);
        const Vec2 q = on_spiral(target);
        if (!reachable(q) && !turned) {
            turned = true;
            m_spiral_direction = -m_spiral_direction;
            m_spiral_angle = previous_angle;
            m_spiral_radius = previous_radius;
        } else if (reachable(q) && (q - pose.position()).norm() >= m_params.lookahead) {
            break;
        }
        advance_spiral(step);
    }
    return on_spiral(target);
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
