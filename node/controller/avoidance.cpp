#include "node/controller/avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::controller {

FrontObstacle front_obstacle(const std::array<double, proximity_sensor_count>& proximity,
                             const std::array<double, proximity_sensor_count>& angles)
{
    // Something behind or beside the robot does not block the way it is heading. The summed
    // lateral push of the forward readings says which side is freer.
    FrontObstacle o;
    for (std::size_t i = 0; i < proximity_sensor_count; ++i) {
        const double a = angles[i];
        if (std::cos(a) <= 1e-9)
            continue;
        o.nearest = std::max(o.nearest, proximity[i]);
        o.push_left -= proximity[i] * std::sin(a);
    }
    return o;
}

} // namespace swarm::controller
