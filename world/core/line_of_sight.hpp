#pragma once
// Who can talk to whom: the e-pucks' range-and-bearing links (paper, Table 1: 0.40 m, line of sight).
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "world/core/link_mask.hpp"
#include "world/core/spatial_grid.hpp"

#include <span>
#include <vector>

namespace swarm::world {

/// Links i–j iff both are alive, their centres are at most comm.range apart and, if
/// comm.line_of_sight, the segment between the centres crosses no third body (alive or dead:
/// a dead e-puck's body still blocks the infrared signal). `grid` must hold `poses`.
LinkMask compute_links(std::span<const Pose> poses, const std::vector<bool>& alive, const SpatialGrid& grid,
                       const CommConfig& comm, double body_radius);

} // namespace swarm::world
