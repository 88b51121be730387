#pragma once
// World-side msg conversions: the clock, the link mask and the world state (robot I/O
// conversions are shared, in msgs/convert.hpp).
#include "Swarm.h"
#include "world/core/world.hpp"

#include <vector>

namespace swarm::world {

swarm_msgs::Links links_msg(Tick tick, const LinkMask& links);
swarm_msgs::WorldState world_state_msg(const World& world, const std::vector<Behaviour>& behaviour);
swarm_msgs::ClockTick tick_msg(const World& world, const std::vector<swarm_msgs::ChainCount>& chain_counts,
                               bool final_tick);

} // namespace swarm::world
