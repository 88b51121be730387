#pragma once
// Differential-drive kinematics of the e-puck, integrated exactly over one tick.
#include "common/geometry.hpp"

namespace swarm::world {

/// Clamps one wheel command to ±max_speed (the e-puck motor limit); a non-finite command is 0.
double clamp_wheel_speed(double speed, double max_speed);

/// The pose after driving the wheels at constant speeds `left`, `right` (m/s) for `dt` seconds,
/// with wheels `wheel_base` metres apart: v = (l + r)/2, ω = (r − l)/wheel_base. Exact closed
/// form: a straight line when ω ≈ 0, otherwise an arc of radius v/ω around the instantaneous
/// centre of curvature. theta is wrapped to [−π, π).
Pose integrate(const Pose& pose, double left, double right, double wheel_base, double dt);

} // namespace swarm::world
