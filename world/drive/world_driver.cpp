#include "world/drive/world_driver.hpp"

#include <algorithm>
#include <chrono>

namespace swarm::world {

WorldDriver::WorldDriver(const ScenarioConfig& config, ClockMode mode, World& world, TraceWriter& trace,
                         FireLog& fire_log, Clock& clock)
    : m_mode(mode), m_total(config.total_ticks()), m_tick_s(config.clock.tick), m_world(world), m_trace(trace),
      m_fire_log(fire_log), m_clock(clock), m_behaviour(world.robot_count(), Behaviour::detect_fire)
{
    m_summary.acknowledged.assign(world.robot_count(), 0);
}

void WorldDriver::pace(WorldTransport& transport, Tick k)
{
    // Tick k's answers are taken at the end of its slot; in slices, so that a stop is seen.
    const auto deadline = *m_start + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(m_tick_s * static_cast<double>(k + 1)));
    while (m_clock.now() < deadline && !transport.stopping())
        m_clock.sleep_until(std::min(deadline, m_clock.now() + std::chrono::milliseconds(50)));
}

bool WorldDriver::tick(WorldTransport& transport)
{
    if (m_world.tick() >= m_total)
        return false;
    if (transport.stopping()) {
        m_summary.interrupted = true;
        return false;
    }
    if (!m_start)
        m_start = m_clock.now();
    const Tick k = m_world.tick();
    transport.publish(m_world, m_behaviour);
    Answers answers;
    if (m_mode == ClockMode::lockstep) {
        answers = transport.await_answers(m_world, m_summary);
    } else {
        pace(transport, k);
        answers = transport.newest_answers(m_world, m_summary);
    }
    std::vector<Actuation> actuation(m_world.robot_count());
    for (RobotId id = 0; id < actuation.size() && id < answers.size(); ++id)
        if (answers[id]) {
            actuation[id] = *answers[id];
            m_behaviour[id] = answers[id]->behaviour;
        }
    for (RobotId id = 0; id < actuation.size(); ++id)
        m_trace.write(k, id, m_world.pose(id), m_behaviour[id]);
    m_world.step(actuation);
    if (const auto& water = m_world.last_water())
        m_fire_log.write(*water);
    // The tick's lines, whole, in one write each; a full disk ends the run with a FileError.
    m_trace.flush();
    m_fire_log.flush();
    m_summary.ticks = m_world.tick();
    m_summary.wall_seconds = m_clock.seconds_since(*m_start);
    return true;
}

const RunSummary& WorldDriver::run(WorldTransport& transport, const std::function<bool()>& after_tick)
{
    while (tick(transport))
        if (after_tick && !after_tick())
            break;
    return m_summary;
}

} // namespace swarm::world
