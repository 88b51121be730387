#pragma once
// The in-process runner's core: the world core, N robot cores and an in-memory bus that takes
// each chain message to its receiver in one tick, as DDS and the lockstep barrier do; each robot's
// delivery core (node/net) then plays the network. The bus is a transport of the same tick
// drivers the DDS programs run (world/drive, node/drive), so the phase order, the flushes and the
// files are theirs. No DDS, no threads: the fast path for experiment sweeps.
#include "node/drive/robot_driver.hpp"
#include "node/robot/robot_node.hpp"
#include "run/layout.hpp"
#include "world/core/world.hpp"
#include "world/drive/world_driver.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/trace_writer.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarm::sim {

class InProcessSwarm final : public world::WorldTransport {
public:
    /// The robots of `config` with their chain identity (robot::run_chain), writing into `dir`
    /// what a DDS run's world and nodes write: trace.tsv, fire.jsonl, events/node-K.jsonl and
    /// chain/node-K.blocks, the stores stamped with `run_id`. Throws FileError.
    InProcessSwarm(const ScenarioConfig& config, const run::RunDir& dir, const std::string& run_id,
                   std::optional<world::LinkScript> links = std::nullopt);

    /// One tick (WorldDriver::tick): false, running nothing, once the duration is over.
    bool step() { return m_driver.tick(*this); }
    /// The run is over: each robot's final line; every file closed (throws FileError when one did
    /// not reach the disk).
    void finish();

    const world::World& world() const { return m_world; }
    const robot::RobotNode& robot(RobotId id) const { return *m_robots.at(id); }
    std::size_t robot_count() const { return m_robots.size(); }

    // The bus, as the driver's transport: every robot steps at once on its readings and on the
    // chain messages sent to it in the previous tick, and answers in lockstep.
    void publish(const world::World& world, const std::vector<Behaviour>& behaviour) override;
    world::Answers await_answers(world::World& world, world::RunSummary& summary) override;
    world::Answers newest_answers(world::World& world, world::RunSummary& summary) override
    {
        return await_answers(world, summary);
    }

private:
    world::World m_world;
    std::vector<std::unique_ptr<robot::RobotNode>> m_robots;
    std::vector<std::unique_ptr<node::RobotDriver>> m_robot_drivers;
    world::TraceWriter m_trace;
    world::FireLog m_fire_log;
    world::WorldDriver m_driver;
    std::vector<SensorReadings> m_readings;      ///< this tick's, published
    std::vector<sync::ChainMessage> m_in_flight; ///< sent during the previous tick
};

} // namespace swarm::sim
