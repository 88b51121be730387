#include "world/core/ground.hpp"

#include <cmath>

namespace swarm::world {

std::array<double, ground_sensor_count>
ground_readings(const Pose& pose, const std::array<Vec2, ground_sensor_count>& sensors, const FirePatch& fire)
{
    std::array<double, ground_sensor_count> readings{};
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    for (std::size_t i = 0; i < ground_sensor_count; ++i) {
        const Vec2& local = sensors[i];
        const Vec2 point{pose.x + c * local.x() - s * local.y(), pose.y + s * local.x() + c * local.y()};
        const bool on_fire = fire.burning && (point - fire.centre).squaredNorm() <= fire.radius * fire.radius;
        readings[i] = on_fire ? 0.0 : 1.0;
    }
    return readings;
}

} // namespace swarm::world
