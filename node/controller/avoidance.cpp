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

FrontObstacle black_ahead(const std::array<double, ground_sensor_count>& ground,
                          const std::array<Vec2, ground_sensor_count>& positions, double black_below)
{
    // The ground sensors sit ahead of the centre, so black under one of them is the patch in the
    // way, at that sensor's bearing: the same push as a proximity reading of 1 there.
    FrontObstacle o;
    for (std::size_t i = 0; i < ground_sensor_count; ++i) {
        if (ground[i] >= black_below)
            continue;
        o.nearest = 1.0;
        const double range = positions[i].norm();
        if (range > 0.0)
            o.push_left -= positions[i].y() / range;
    }
    return o;
}

FrontObstacle combine(const FrontObstacle& a, const FrontObstacle& b)
{
    return FrontObstacle{std::max(a.nearest, b.nearest), a.push_left + b.push_left};
}

} // namespace swarm::controller
