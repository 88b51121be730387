#pragma once
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace swarm {

using Vec2 = Eigen::Vector2d;

/// A planar pose in the common (arena) frame: x, y in metres, theta in radians, counter-clockwise
/// from the +x axis. The arena's centre is the origin.
struct Pose {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;

    Vec2 position() const { return {x, y}; }
    friend bool operator==(const Pose&, const Pose&) = default;
};

/// Wraps an angle into [-pi, pi). An angle already there is returned bit for bit: a robot that
/// does not turn keeps exactly its heading (the fmod round trip would perturb it).
inline double wrap_angle(double a)
{
    if (a >= -std::numbers::pi && a < std::numbers::pi)
        return a;
    constexpr double two_pi = 2.0 * std::numbers::pi;
    a = std::fmod(a + std::numbers::pi, two_pi);
    if (a < 0)
        a += two_pi;
    return a - std::numbers::pi;
}

inline double deg_to_rad(double d) { return d * std::numbers::pi / 180.0; }

} // namespace swarm
