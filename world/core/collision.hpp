#pragma once
// Keeps bodies apart: how far a robot may translate this tick without touching a wall or
// another body.
#include "common/geometry.hpp"
#include "common/robot_io.hpp"
#include "world/core/arena.hpp"

#include <span>

namespace swarm::world {

/// What one moving robot can bump into: the walls and the bodies listed in `nearby`
/// (ids into `poses`; `self` is skipped).
struct Obstacles {
    const Arena& arena;
    std::span<const Pose> poses;
    std::span<const RobotId> nearby;
    RobotId self = 0;
    double body_radius = 0.0;

    /// True if a body at `position` is inside the walls and overlaps no other body
    /// (centre distance ≥ 2·body_radius; touching allowed).
    bool is_free(const Vec2& position) const;
};

/// Bisection steps. The resolution is relative to the tick's travel, not to the remaining gap, so
/// a robot pushing on an obstacle stalls at up to travel/2^steps from it: 10 steps would leave a
/// 13 µm gap at the e-puck's top speed; 32 leave ≈ 3 pm, i.e. contact. Only blocked robots pay.
inline constexpr int collision_bisection_steps = 32;

/// The point on from→to reached by the largest free fraction of the translation: `to` if it is
/// free, otherwise the last free point found by bisection, `from` at worst (`from` is assumed free).
/// A tick's translation (≤ 13 mm) is much shorter than a body, so the only way across an obstacle
/// within one tick is a graze (< 0.3 mm deep); the pose at the end of every tick is always free.
Vec2 free_translation(const Vec2& from, const Vec2& to, const Obstacles& obstacles,
                      int steps = collision_bisection_steps);

} // namespace swarm::world
