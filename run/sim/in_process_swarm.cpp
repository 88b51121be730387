#include "run/sim/in_process_swarm.hpp"

#include "node/chain/genesis.hpp"
#include "node/robot/run_chain.hpp"
#include "run/robots.hpp"

#include <filesystem>

namespace swarm::sim {

namespace {

world::World make_world(const ScenarioConfig& config, std::optional<world::LinkScript> links)
{
    world::World world(config);
    if (links)
        world.script_links(std::move(*links));
    return world;
}

const run::RunDir& with_folders(const run::RunDir& dir)
{
    std::filesystem::create_directories(dir.events());
    std::filesystem::create_directories(dir.chain());
    return dir;
}

} // namespace

InProcessSwarm::InProcessSwarm(const ScenarioConfig& config, const run::RunDir& dir, const std::string& run_id,
                               std::optional<world::LinkScript> links)
    : m_world(make_world(config, std::move(links))), m_trace(with_folders(dir).trace().string()),
      m_fire_log(dir.fire_log().string()),
      // The bus answers at once, so swarm-sim runs lockstep whatever clock.mode says.
      m_driver(config, ClockMode::lockstep, m_world, m_trace, m_fire_log, steady_clock())
{
    auto identity = robot::run_chain(config);
    const chain_files::StoreOwner owner{chain::genesis_hash(identity.genesis), run_id};
    for (RobotId id = 0; id < identity.keys.size(); ++id) {
        m_robots.push_back(run::make_robot(config, identity.genesis, id, std::move(identity.keys[id])));
        m_robot_drivers.push_back(std::make_unique<node::RobotDriver>(
            *m_robots.back(),
            node::RobotFiles{dir.event_log(id).string(), dir.block_store(id).string(), owner, std::nullopt}));
    }
}

void InProcessSwarm::publish(const world::World& world, const std::vector<Behaviour>&)
{
    m_readings.resize(m_robots.size());
    for (RobotId id = 0; id < m_robots.size(); ++id)
        m_readings[id] = world.sense(id);
}

world::Answers InProcessSwarm::await_answers(world::World&, world::RunSummary& summary)
{
    const auto n = m_robots.size();
    // The transport: what j sent during tick k−1 is in i's hands at the start of tick k. Whether
    // and when the network delivers it is i's delivery core's business (node/net), as in the
    // DDS run.
    std::vector<std::vector<sync::ChainMessage>> inbox(n);
    for (auto& m : m_in_flight)
        if (m.receiver < n)
            inbox[m.receiver].push_back(std::move(m));
    m_in_flight.clear();

    world::Answers answers(n);
    for (RobotId id = 0; id < n; ++id) {
        auto out = m_robot_drivers[id]->tick(m_readings[id], std::move(inbox[id]));
        answers[id] = out.actuation;
        ++summary.acknowledged[id];
        for (auto& m : out.outbox)
            m_in_flight.push_back(std::move(m));
    }
    return answers;
}

void InProcessSwarm::finish()
{
    const Tick ticks = m_world.tick();
    const Tick last = ticks == 0 ? 0 : ticks - 1;
    for (auto& driver : m_robot_drivers)
        driver->finish(last);
    m_trace.close();
    m_fire_log.close();
}

} // namespace swarm::sim
