#pragma once
#include "common/robot_io.hpp"

#include <array>

namespace swarm::controller {

/// What the forward-facing proximity sensors see, for turning away from obstacles.
struct FrontObstacle {
    double nearest = 0.0;   ///< the strongest forward reading (0 = nothing, 1 = contact)
    double push_left = 0.0; ///< > 0: the obstacles are on the right, turning left frees the way
};

/// Summarises the proximity sensors facing forward (|angle| < 90°); angles in radians, CCW from
/// the heading, ordered as `proximity`.
FrontObstacle front_obstacle(const std::array<double, proximity_sensor_count>& proximity,
                             const std::array<double, proximity_sensor_count>& angles);

} // namespace swarm::controller
