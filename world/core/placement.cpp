#include "world/core/placement.hpp"

#include <numbers>
#include <string>

namespace swarm::world {

Placed<FirePatch> place_fire(const Arena& arena, double diameter, Rng& rng)
{
    const double radius = 0.5 * diameter;
    const double span = arena.half_side - radius;
    if (!(radius >= 0.0) || !(span >= 0.0))
        return PlacementFailure{"fire patch of diameter " + std::to_string(diameter) +
                                " m does not fit in an arena of side " + std::to_string(2.0 * arena.half_side) + " m"};
    FirePatch fire;
    fire.radius = radius;
    fire.centre = Vec2{rng.uniform(-span, span), rng.uniform(-span, span)};
    fire.burning = true;
    return fire;
}

Placed<std::vector<Pose>> place_robots(int count, const Arena& arena, double body_radius, const FirePatch& fire,
                                       Rng& rng)
{
    if (count < 0)
        return PlacementFailure{"swarm.robots must not be negative, got " + std::to_string(count)};
    const double span = arena.half_side - body_radius;
    if (count > 0 && !(span >= 0.0))
        return PlacementFailure{"a robot of radius " + std::to_string(body_radius) +
                                " m does not fit in an arena of side " + std::to_string(2.0 * arena.half_side) + " m"};

    const double min_distance2 = 4.0 * body_radius * body_radius;
    const double fire_clearance = fire.radius + body_radius;
    std::vector<Pose> poses;
    poses.reserve(static_cast<std::size_t>(count));
    for (int robot = 0; robot < count; ++robot) {
        bool placed = false;
        for (int attempt = 0; attempt < placement_attempts_per_robot && !placed; ++attempt) {
            const Vec2 p{rng.uniform(-span, span), rng.uniform(-span, span)};
            if ((p - fire.centre).squaredNorm() < fire_clearance * fire_clearance)
                continue;
            bool overlaps = false;
            for (const Pose& other : poses) {
                if ((p - other.position()).squaredNorm() < min_distance2) {
                    overlaps = true;
                    break;
                }
            }
            if (overlaps)
                continue;
            // Heading drawn only for an accepted position, so rejections do not shift it.
            poses.push_back(Pose{p.x(), p.y(), rng.uniform(-std::numbers::pi, std::numbers::pi)});
            placed = true;
        }
        if (!placed)
            return PlacementFailure{"cannot place robot " + std::to_string(robot) + " of " + std::to_string(count) +
                                    " without overlap in an arena of " +
                                    std::to_string(4.0 * arena.half_side * arena.half_side) + " m² after " +
                                    std::to_string(placement_attempts_per_robot) +
                                    " attempts: lower swarm.robots or enlarge arena.area"};
    }
    return poses;
}

} // namespace swarm::world
