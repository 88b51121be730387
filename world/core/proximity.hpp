#pragma once
// The e-puck's 8 infrared proximity sensors, modelled as rays (as ARGoS's e-puck proximity
// sensor does): linear reading 1 at contact, 0 at or beyond the range.
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "world/core/arena.hpp"

#include <array>
#include <span>

namespace swarm::world {

/// Readings of robot `self` at poses[self]. Each sensor is a ray from the body surface
/// (centre + radius·dir) along heading + angle, of length robot.proximity_range; it sees the walls
/// and the bodies listed in `nearby` (alive or dead). reading = 1 − d/range for the nearest hit.
std::array<double, proximity_sensor_count> proximity_readings(RobotId self, std::span<const Pose> poses,
                                                              std::span<const RobotId> nearby, const RobotConfig& robot,
                                                              const Arena& arena);

} // namespace swarm::world
