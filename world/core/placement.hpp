#pragma once
// Initial layout of a run: the fire patch, then the robots (paper, Section 4: robots start at
// random positions and must find the fire).
#include "common/rng.hpp"
#include "common/robot_io.hpp"
#include "world/core/arena.hpp"
#include "world/core/fire_patch.hpp"

#include <vector>

namespace swarm::world {

/// Rejection-sampling budget per robot before placement is declared impossible.
inline constexpr int placement_attempts_per_robot = 10000;

/// A burning disc of `diameter`, uniformly at random fully inside the arena.
/// Throws std::invalid_argument if it does not fit.
FirePatch place_fire(const Arena& arena, double diameter, Rng& rng);

/// `count` poses, uniformly at random with uniform headings in [−π, π): bodies fully inside the
/// walls, no two overlapping (centre distance ≥ 2·radius), none touching the fire patch (centre
/// distance ≥ fire radius + radius). Throws std::invalid_argument if a robot cannot be placed
/// within placement_attempts_per_robot draws.
std::vector<Pose> place_robots(int count, const Arena& arena, double body_radius, const FirePatch& fire, Rng& rng);

} // namespace swarm::world
