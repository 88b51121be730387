#pragma once
#include "common/geometry.hpp"

namespace swarm::world {

/// The fire: a black disc on the floor (paper, Section 4), seen by the ground sensors while burning.
struct FirePatch {
    Vec2 centre{0.0, 0.0};
    double radius = 0.0;
    bool burning = true;
};

} // namespace swarm::world
