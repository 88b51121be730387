#pragma once
#include "common/robot_io.hpp"

#include <vector>

namespace swarm::world {

/// The fire: a black disc on the floor (paper, Section 4), seen by the ground sensors while burning.
struct FirePatch {
    Vec2 centre{0.0, 0.0};
    double radius = 0.0;
    bool burning = true;
};

/// What the robots' water did in one tick (only ticks in which some robot turned it on).
struct WaterEvent {
    Tick tick = 0;
    std::vector<RobotId> started;  ///< turned their water on in this tick
    std::vector<RobotId> at_patch; ///< of those, the ones at the patch
    bool put_out = false;          ///< the fire went out in this tick
    /// When put out: the robots whose shots did it (at the patch, within fire.shot_window).
    std::vector<RobotId> shooters{};
};

} // namespace swarm::world
