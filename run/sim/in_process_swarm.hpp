#pragma once
// The in-process runner's core: the world core, N robot cores and an in-memory bus that takes
// each chain message to its receiver in one tick, as DDS and the lockstep barrier do; each robot's
// delivery core (node/net) then plays the network. No DDS, no threads: the fast path for
// experiment sweeps, held byte-identical to the multi-process run by a system test.
#include "node/robot/robot_node.hpp"
#include "world/core/world.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarm::sim {

class InProcessSwarm {
public:
    /// `keys[k]` is robot k's key (a sealer of `genesis`).
    InProcessSwarm(const ScenarioConfig& config, const chain::Genesis& genesis, std::vector<chain::KeyPair> keys,
                   std::optional<world::LinkScript> links = std::nullopt);

    /// Called per robot per tick with what the world trace records.
    using TraceFn = std::function<void(Tick, RobotId, const Pose&, Behaviour)>;
    /// Called with each robot's event line (never empty).
    using EventFn = std::function<void(RobotId, const std::string&)>;

    /// One tick in the world's phase order: sense; each robot steps with the chain messages
    /// sent to it in the previous tick; act and physics.
    void step(const TraceFn& trace, const EventFn& events);

    const world::World& world() const { return m_world; }
    const robot::RobotNode& robot(RobotId id) const { return *m_robots.at(id); }
    std::size_t robot_count() const { return m_robots.size(); }

private:
    world::World m_world;
    std::vector<std::unique_ptr<robot::RobotNode>> m_robots;
    /// Messages sent during the previous tick.
    std::vector<sync::ChainMessage> m_in_flight;
};

} // namespace swarm::sim
