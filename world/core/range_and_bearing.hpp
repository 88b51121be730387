#pragma once
// The e-puck's range-and-bearing board: what a receiver measures of each linked neighbour.
#include "common/robot_io.hpp"
#include "world/core/link_mask.hpp"

#include <span>
#include <vector>

namespace swarm::world {

/// One reading per linked neighbour of `self`, sorted by id: range = centre distance, bearing =
/// the neighbour's direction in the receiver's frame (CCW from its heading), in [−π, π).
std::vector<RabReading> rab_readings(RobotId self, std::span<const Pose> poses, const LinkMask& links);

} // namespace swarm::world
