#include "world/core/range_and_bearing.hpp"

#include <cmath>

namespace swarm::world {

std::vector<RabReading> rab_readings(RobotId self, std::span<const Pose> poses, const LinkMask& links)
{
    std::vector<RabReading> readings;
    if (self >= links.size())
        return readings;
    const Pose& receiver = poses[self];
    const auto& neighbours = links.neighbours(self); // already sorted by id
    readings.reserve(neighbours.size());
    for (const RobotId other : neighbours) {
        const double dx = poses[other].x - receiver.x;
        const double dy = poses[other].y - receiver.y;
        readings.push_back(RabReading{other, std::hypot(dx, dy), wrap_angle(std::atan2(dy, dx) - receiver.theta)});
    }
    return readings;
}

} // namespace swarm::world
