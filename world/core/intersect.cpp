#include "world/core/intersect.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::world {

std::optional<double> ray_disc_distance(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius)
{
    // |origin + t·dir − centre|² = radius²  ⇔  t² + 2bt + c = 0 with |dir| = 1.
    const Vec2 w = origin - centre;
    const double b = w.dot(dir);
    const double c = w.squaredNorm() - radius * radius;
    if (c <= 0.0)
        return 0.0;
    const double discriminant = b * b - c;
    if (discriminant < 0.0)
        return std::nullopt;
    // c > 0: both roots have the same sign; a negative one means the disc is behind the ray.
    const double t = -b - std::sqrt(discriminant);
    if (t < 0.0)
        return std::nullopt;
    return t;
}

bool segment_hits_disc(const Vec2& a, const Vec2& b, const Vec2& centre, double radius)
{
    const Vec2 ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((centre - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Vec2 closest = a + t * ab;
    return (centre - closest).squaredNorm() < radius * radius;
}

} // namespace swarm::world
