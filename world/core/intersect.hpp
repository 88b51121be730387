#pragma once
// Ray and segment tests against robot bodies (discs), shared by the proximity sensors and
// the line-of-sight check.
#include "common/geometry.hpp"

#include <optional>

namespace swarm::world {

/// Distance t ≥ 0 along the unit direction `dir` from `origin` to the first point of the disc
/// (`centre`, `radius`); 0 if `origin` is inside it; nullopt if the ray misses it.
std::optional<double> ray_disc_distance(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius);

/// True if the segment a–b passes strictly closer than `radius` to `centre`.
bool segment_hits_disc(const Vec2& a, const Vec2& b, const Vec2& centre, double radius);

} // namespace swarm::world
