#pragma once
#include "config/scenario.hpp"
#include "node/controller/controller.hpp"

namespace swarm::node {

/// How a node's run ended: main turns it into the exit code.
enum class NodeExit { finished = 0, stopped = 0, world_lost = 3 };

/// The node's DDS edge: reads its own sensors and the shared clock, runs the controller once per
/// tick, publishes the actuation that acknowledges the tick.
class NodeAdapter {
public:
    NodeAdapter(const ScenarioConfig& config, RobotId id);
    ~NodeAdapter();
    NodeAdapter(const NodeAdapter&) = delete;
    NodeAdapter& operator=(const NodeAdapter&) = delete;

    /// Runs until the world's final tick, a stop signal, or the world goes away.
    NodeExit run();

private:
    struct Impl;
    Impl* m_impl;
};

} // namespace swarm::node
