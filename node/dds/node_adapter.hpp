#pragma once
#include "common/clock.hpp"
#include "config/scenario.hpp"
#include "msgs/run_scope.hpp"
#include "node/robot/robot_node.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace swarm::dds {
class Participant;
}

namespace swarm::node {

/// How a node's run ended: main turns it into the exit code.
enum class NodeExit { finished = 0, world_lost = 3, no_world = 4, declared_dead = 5 };

/// The node's files (main names them, from run/layout.hpp).
struct NodeFiles {
    std::string event_log;   ///< JSON lines (node/robot/event_log.hpp)
    std::string stats;       ///< its traffic figures
    std::string block_store; ///< every block its tree accepted (node/chain_files/block_store.hpp)
    std::string run_id;      ///< the run's id, which the block store is stamped with
    /// Created once the node has matched the world's clock and its sensors: what a launcher that
    /// starts nodes in waves waits on. Empty: none.
    std::string found_world;
};

/// A node that finds its robot's files from an earlier process of the run (issue 10), whose
/// chain main has restored from the store. The files are left as they are until the world's
/// first tick says the robot is alive; then the node goes on appending to them.
struct Restart {
    std::size_t reloaded_blocks = 0; ///< blocks restored from the store
    std::size_t store_bytes = 0;     ///< the store's whole records (read_block_store's valid_bytes), kept
};

/// The node's DDS edge: reads its own sensors, the shared clock and the chain messages addressed
/// to it; holds tick k+1 back until every chain message its linked peers sent in tick k is here
/// (lockstep); runs the robot once per tick; publishes its chain messages and the actuation that
/// acknowledges the tick.
class NodeAdapter {
public:
    /// `participant`: the process's (container_participant), which may hold other robots' nodes
    /// too; each node has its own endpoints on it. A new node creates (or replaces) its files at
    /// once; a restarted one opens them when it rejoins, or never, when the world has declared
    /// its robot dead (NodeExit::declared_dead). `clock` times the start-up and the barrier.
    NodeAdapter(const ScenarioConfig& config, dds::Participant& participant, robot::RobotNode& robot, NodeFiles files,
                std::optional<Restart> restart = std::nullopt, Clock& clock = steady_clock());
    ~NodeAdapter();
    NodeAdapter(const NodeAdapter&) = delete;
    NodeAdapter& operator=(const NodeAdapter&) = delete;

    /// Runs until the world's final tick or a stop signal (finished), or the world goes away.
    NodeExit run();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// The one DDS participant of a swarm-node process that holds robots `first`..`last` (issue 11:
/// several robots to a process, or one): participant id first + 1, or, for a restarted process,
/// an id no killed process held.
std::unique_ptr<dds::Participant> container_participant(const ScenarioConfig& config, const dds::RunScope& run,
                                                        RobotId first, RobotId last, bool restarted);

} // namespace swarm::node
