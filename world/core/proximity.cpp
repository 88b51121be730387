#include "world/core/proximity.hpp"

#include "world/core/intersect.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::world {

std::array<double, proximity_sensor_count> proximity_readings(RobotId self, std::span<const Pose> poses,
                                                              std::span<const RobotId> nearby, const RobotConfig& robot,
                                                              const Arena& arena)
{
    std::array<double, proximity_sensor_count> readings{};
    const Pose& pose = poses[self];
    const Vec2 centre = pose.position();
    const double range = robot.proximity_range;
    if (!(range > 0.0))
        return readings;

    for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
        const double angle = pose.theta + deg_to_rad(robot.proximity_angles_deg[s]);
        const Vec2 dir{std::cos(angle), std::sin(angle)};
        const Vec2 origin = centre + robot.body_radius * dir;

        double nearest = arena.distance_to_wall(origin, dir);
        for (const RobotId other : nearby) {
            if (other == self)
                continue;
            if (const auto hit = ray_disc_distance(origin, dir, poses[other].position(), robot.body_radius))
                nearest = std::min(nearest, *hit);
        }
        if (nearest <= range)
            readings[s] = std::clamp(1.0 - nearest / range, 0.0, 1.0);
    }
    return readings;
}

} // namespace swarm::world
