#pragma once
// Chain messages packed into the robot-state samples (dds.chain: world; config/scenario.hpp): a
// node's outbox in its actuation, the world's relay of a robot's inbox in its sensors. Packed as
// bytes (a count, then each swarm_msgs::ChainMessage in CDR), not as an IDL sequence of
// ChainMessage: fastddsgen sizes an unbounded sequence as 100 elements, and a sequence of 100
// chain messages of 100 blocks of 100 transactions made constructing the Sensors and Actuation
// type support take half a second each (the world makes one per robot).
#include "Swarm.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::dds {

std::vector<std::uint8_t> pack(const std::vector<swarm_msgs::ChainMessage>& messages);
/// nullopt for bytes that are not a bundle (a peer's bad sample: the caller counts it).
std::optional<std::vector<swarm_msgs::ChainMessage>> unpack(const std::vector<std::uint8_t>& bytes);

} // namespace swarm::dds
