#include "world/core/collision.hpp"

namespace swarm::world {

bool Obstacles::is_free(const Vec2& position) const
{
    if (!arena.contains_disc(position, body_radius))
        return false;
    const double min_distance2 = 4.0 * body_radius * body_radius;
    for (const RobotId other : nearby) {
        if (other == self)
            continue;
        if ((position - poses[other].position()).squaredNorm() < min_distance2)
            return false;
    }
    return true;
}

Vec2 free_translation(const Vec2& from, const Vec2& to, const Obstacles& obstacles, int steps)
{
    if (obstacles.is_free(to))
        return to;
    // Every accepted point went through is_free() as the very value returned, so the
    // no-overlap invariant holds in floating point, not only in exact arithmetic.
    Vec2 reached = from;
    double free_fraction = 0.0;
    double blocked_fraction = 1.0;
    for (int i = 0; i < steps; ++i) {
        const double mid = 0.5 * (free_fraction + blocked_fraction);
        const Vec2 candidate = from + mid * (to - from);
        if (obstacles.is_free(candidate)) {
            free_fraction = mid;
            reached = candidate;
        } else {
            blocked_fraction = mid;
        }
    }
    return reached;
}

} // namespace swarm::world
