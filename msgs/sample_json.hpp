#pragma once
// One JSON object per sample, every field decoded under its IDL name: what `swarm-monitor echo`
// prints and what a recording's reader sees. Octet arrays (hashes, addresses, signatures) are
// lowercase hex strings; sequences are arrays.
#include "Swarm.h"

#include <string>

namespace swarm::dds {

std::string to_json(const swarm_msgs::ClockTick& msg);
std::string to_json(const swarm_msgs::Sensors& msg);
std::string to_json(const swarm_msgs::Links& msg);
std::string to_json(const swarm_msgs::Actuation& msg);
std::string to_json(const swarm_msgs::WorldState& msg);
std::string to_json(const swarm_msgs::ChainMessage& msg);

} // namespace swarm::dds
