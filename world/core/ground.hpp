#pragma once
// The e-puck's 3 ground sensors: they see the black fire patch on the white floor.
#include "common/robot_io.hpp"
#include "world/core/fire_patch.hpp"

#include <array>

namespace swarm::world {

/// 0.0 for a sensor (robot frame: x forward, y left) over the burning fire patch, 1.0 elsewhere.
std::array<double, ground_sensor_count>
ground_readings(const Pose& pose, const std::array<Vec2, ground_sensor_count>& sensors, const FirePatch& fire);

} // namespace swarm::world
