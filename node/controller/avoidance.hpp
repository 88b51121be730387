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

/// The fire patch as an obstacle: every ground sensor reading below `black_below` is a contact
/// (reading 1) at that sensor's bearing. `positions` are the sensors' (x forward, y left) offsets in
/// metres from the robot's centre, ordered as `ground`.
FrontObstacle black_ahead(const std::array<double, ground_sensor_count>& ground,
                          const std::array<Vec2, ground_sensor_count>& positions, double black_below);

/// Both at once: the nearer of the two, and their pushes together.
FrontObstacle combine(const FrontObstacle& a, const FrontObstacle& b);

} // namespace swarm::controller
