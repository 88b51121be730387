#pragma once
// Initial layout of a run: the fire patch, then the robots (paper, Section 4: robots start at
// random positions and must find the fire).
#include "common/rng.hpp"
#include "common/robot_io.hpp"
#include "world/core/arena.hpp"
#include "world/core/fire_patch.hpp"

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace swarm::world {

/// Rejection-sampling budget per robot before placement is declared impossible.
inline constexpr int placement_attempts_per_robot = 10000;

/// Why a layout is impossible: one sentence for the user, naming what to change.
struct PlacementFailure {
    std::string reason;
};

/// A layout, or why there is none. The core returns it; the World constructor, an edge to its
/// caller, turns a failure into an exception.
template <class T> class [[nodiscard]] Placed {
public:
    Placed(T value) : m_v(std::in_place_index<0>, std::move(value)) {}
    Placed(PlacementFailure failure) : m_v(std::in_place_index<1>, std::move(failure)) {}

    bool ok() const { return m_v.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return std::get<0>(m_v); }
    T&& value() && { return std::get<0>(std::move(m_v)); }
    const std::string& reason() const { return std::get<1>(m_v).reason; }

private:
    std::variant<T, PlacementFailure> m_v;
};

/// A burning disc of `diameter`, uniformly at random fully inside the arena, or a failure if it
/// does not fit (then `rng` is untouched).
Placed<FirePatch> place_fire(const Arena& arena, double diameter, Rng& rng);

/// `count` poses, uniformly at random with uniform headings in [−π, π): bodies fully inside the
/// walls, no two overlapping (centre distance ≥ 2·radius), none touching the fire patch (centre
/// distance ≥ fire radius + radius). A failure if `count` is negative, a body does not fit, or a
/// robot cannot be placed within placement_attempts_per_robot draws.
Placed<std::vector<Pose>> place_robots(int count, const Arena& arena, double body_radius, const FirePatch& fire,
                                       Rng& rng);

} // namespace swarm::world
