#pragma once
// Where a robot is put together: its honest node, and for a Byzantine robot of the config the
// faulty minds that act on it. The one place both the in-process runner and swarm-node build a
// robot, so that the honest robot needs to know no liar.
#include "config/scenario.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/robot/robot_node.hpp"

#include <memory>

namespace swarm::run {

std::unique_ptr<robot::RobotNode> make_robot(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id,
                                             chain::KeyPair key);

} // namespace swarm::run
