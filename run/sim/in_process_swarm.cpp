#include "run/sim/in_process_swarm.hpp"

#include "run/robots.hpp"

namespace swarm::sim {

InProcessSwarm::InProcessSwarm(const ScenarioConfig& config, const chain::Genesis& genesis,
                               std::vector<chain::KeyPair> keys, std::optional<world::LinkScript> links)
    : m_world(config)
{
    if (links)
        m_world.script_links(std::move(*links));
    for (RobotId id = 0; id < keys.size(); ++id)
        m_robots.push_back(run::make_robot(config, genesis, id, std::move(keys[id])));
}

void InProcessSwarm::step(const TraceFn& trace, const EventFn& events)
{
    const Tick k = m_world.tick();
    const auto n = m_robots.size();

    // The transport: what j sent during tick k−1 is in i's hands at the start of tick k. Whether
    // and when the network delivers it is i's delivery core's business (node/net), as in the
    // DDS run.
    std::vector<std::vector<sync::ChainMessage>> inbox(n);
    for (auto& m : m_in_flight)
        if (m.receiver < n)
            inbox[m.receiver].push_back(std::move(m));
    m_in_flight.clear();

    std::vector<Actuation> actuation(n);
    for (RobotId id = 0; id < n; ++id) {
        auto out = m_robots[id]->step(m_world.sense(id), std::move(inbox[id]));
        actuation[id] = out.actuation;
        for (auto& m : out.outbox)
            m_in_flight.push_back(std::move(m));
        if (!out.event_line.empty())
            events(id, out.event_line);
    }
    for (RobotId id = 0; id < n; ++id)
        trace(k, id, m_world.pose(id), actuation[id].behaviour);
    m_world.step(actuation);
}

} // namespace swarm::sim
