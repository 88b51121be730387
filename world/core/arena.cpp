#include "world/core/arena.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::world {

bool Arena::contains_disc(const Vec2& centre, double radius) const
{
    return std::abs(centre.x()) + radius <= half_side && std::abs(centre.y()) + radius <= half_side;
}

double Arena::distance_to_wall(const Vec2& origin, const Vec2& dir) const
{
    double nearest = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis) {
        const double d = dir[axis];
        if (d == 0.0)
            continue;
        const double wall = d > 0.0 ? half_side : -half_side;
        nearest = std::min(nearest, (wall - origin[axis]) / d);
    }
    return std::max(0.0, nearest);
}

} // namespace swarm::world
