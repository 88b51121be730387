#pragma once
#include "config/scenario.hpp"
#include "msgs/run_scope.hpp"
#include "node/robot/robot_node.hpp"

#include <memory>
#include <string>

namespace swarm::node {

/// How a node's run ended: main turns it into the exit code.
enum class NodeExit { finished = 0, world_lost = 3, no_world = 4 };

/// The node's DDS edge: reads its own sensors, the shared clock and the chain messages addressed
/// to it; holds tick k+1 back until every chain message its linked peers sent in tick k is here
/// (lockstep); runs the robot once per tick; publishes its chain messages and the actuation that
/// acknowledges the tick.
class NodeAdapter {
public:
    /// `run`: the DDS scope of the run (its domain and id); `event_log`: the path of the node's
    /// JSON-lines event log; `stats`: of its traffic figures.
    NodeAdapter(const ScenarioConfig& config, const dds::RunScope& run, robot::RobotNode& robot,
                const std::string& event_log, const std::string& stats);
    ~NodeAdapter();
    NodeAdapter(const NodeAdapter&) = delete;
    NodeAdapter& operator=(const NodeAdapter&) = delete;

    /// Runs until the world's final tick or a stop signal (finished), or the world goes away.
    NodeExit run();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace swarm::node
