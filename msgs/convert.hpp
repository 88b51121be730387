#pragma once
// msg ↔ domain conversions for the robot's I/O, used by both sides of the wire.
#include "Swarm.h"
#include "common/robot_io.hpp"

#include <map>
#include <optional>

namespace swarm::dds {

swarm_msgs::Sensors to_msg(RobotId id, const SensorReadings& readings);
SensorReadings from_msg(const swarm_msgs::Sensors& msg);

/// `tick` < 0 is the node's "ready" announcement before tick 0. `chain_sent`: chain messages
/// sent during the tick, per receiver (the world relays them as the lockstep barrier).
swarm_msgs::Actuation to_msg(RobotId id, std::int64_t tick, const Actuation& actuation,
                             const std::map<RobotId, std::uint32_t>& chain_sent);

/// Nullopt when the command cannot be applied (a non-finite speed or an unknown behaviour):
/// the world then treats the robot as standing still rather than integrating garbage.
std::optional<Actuation> from_msg(const swarm_msgs::Actuation& msg);

} // namespace swarm::dds
