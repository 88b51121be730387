#include "run/robots.hpp"

#include "node/byzantine/adversary.hpp"

namespace swarm::run {

std::unique_ptr<robot::RobotNode> make_robot(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id,
                                             chain::KeyPair key)
{
    auto minds = byzantine::faulty_minds(config, genesis, id, key);
    return std::make_unique<robot::RobotNode>(config, genesis, id, std::move(key), std::move(minds));
}

} // namespace swarm::run
