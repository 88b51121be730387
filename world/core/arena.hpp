#pragma once
// The arena: a square centred at the origin, walls at ±half_side.
#include "common/geometry.hpp"

namespace swarm::world {

struct Arena {
    double half_side = 0.0;

    /// True if a disc of `radius` at `centre` lies inside the walls (touching allowed).
    bool contains_disc(const Vec2& centre, double radius) const;

    /// Distance along the unit direction `dir` from `origin` (inside the arena) to the first
    /// wall; 0 if `origin` is on or beyond a wall it is heading into.
    double distance_to_wall(const Vec2& origin, const Vec2& dir) const;
};

} // namespace swarm::world
