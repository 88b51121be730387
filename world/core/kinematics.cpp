#include "world/core/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::world {

double clamp_wheel_speed(double speed, double max_speed)
{
    if (!std::isfinite(speed))
        return 0.0;
    const double limit = std::max(0.0, max_speed);
    return std::min(std::max(speed, -limit), limit);
}

Pose integrate(const Pose& pose, double left, double right, double wheel_base, double dt)
{
    const double v = 0.5 * (left + right);
    const double omega = (right - left) / wheel_base;
    const double half_turn = 0.5 * omega * dt;

    // The arc's chord has length 2·(v/ω)·sin(ωdt/2) = v·dt·sinc(ωdt/2) and points along the mean
    // heading θ + ωdt/2. This form is the exact arc, needs no special case for v = 0 (spin in
    // place) and, unlike R·(sin(θ+ωdt) − sin θ), does not cancel catastrophically as ω → 0.
    const double sinc = std::abs(half_turn) < 1e-9 ? 1.0 : std::sin(half_turn) / half_turn;
    const double chord = v * dt * sinc;
    const double mean_heading = pose.theta + half_turn;

    return Pose{
        pose.x + chord * std::cos(mean_heading),
        pose.y + chord * std::sin(mean_heading),
        wrap_angle(pose.theta + omega * dt),
    };
}

} // namespace swarm::world
