#pragma once
// The world's side of a tick, written once for both transports (the in-process bus of swarm-sim
// and DDS): what the robots are told, when their answers are taken, and the order in which the
// world traces, moves and logs. A transport only carries: it publishes what the driver hands it
// and brings back the robots' answers. So swarm-sim and a DDS run agree on the phase order by
// construction, and the realtime pacing is tested with a clock the test moves.
#include "common/clock.hpp"
#include "config/scenario.hpp"
#include "world/core/world.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/trace_writer.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace swarm::world {

/// What a run did, for world-summary.json and the tests that hold the clock to its rules.
struct RunSummary {
    Tick ticks = 0;                          ///< ticks simulated
    std::vector<std::uint64_t> acknowledged; ///< per robot: ticks it acknowledged in time
    std::vector<RobotId> dead;               ///< robots declared dead, in order
    std::vector<Tick> died_at;               ///< the tick each of them was declared dead
    /// A node that came up again while its robot was alive (issue 10): the robot, and the tick
    /// the world was at when it did; it rejoins at that tick.
    struct Restart {
        RobotId robot = 0;
        Tick tick = 0;
    };
    std::vector<Restart> restarts;
    std::uint64_t invalid_actuations = 0; ///< commands that could not be applied
    double wall_seconds = 0.0;            ///< from tick 0 to the end
    bool interrupted = false;             ///< stopped by a signal before the duration
};

/// Per robot, the actuation it answered a tick with; nullopt for a robot that gave none the
/// world can apply (dead, late in lockstep, or invalid): it stands still and keeps its last
/// reported behaviour.
using Answers = std::vector<std::optional<Actuation>>;

/// What carries a tick between the world and the robots.
class WorldTransport {
public:
    virtual ~WorldTransport() = default;
    /// Tick world.tick() begins: each robot alive gets its readings, and observers the links and
    /// the state (`behaviour`: each robot's last reported).
    virtual void publish(const World& world, const std::vector<Behaviour>& behaviour) = 0;
    /// Lockstep: every robot alive has answered the tick (or been declared dead in `summary`).
    virtual Answers await_answers(World& world, RunSummary& summary) = 0;
    /// Realtime: the newest answer of each robot alive, whatever tick it answered.
    virtual Answers newest_answers(World& world, RunSummary& summary) = 0;
    /// A stop was asked for (a signal): the driver ends the run after the tick in hand.
    virtual bool stopping() const { return false; }
};

class WorldDriver {
public:
    /// `mode`: how answers are taken, which the DDS run takes from clock.mode; the in-process bus,
    /// whose robots always answer at once, runs lockstep. `clock` paces realtime ticks.
    WorldDriver(const ScenarioConfig& config, ClockMode mode, World& world, TraceWriter& trace, FireLog& fire_log,
                Clock& clock);

    /// One tick: publish; take the answers (lockstep: all of them; realtime: at the tick's
    /// deadline on the clock, counted from the first tick); trace the poses before the move;
    /// move; log the water; flush the tick's lines, whole. Returns false, running nothing, once
    /// the duration is over or a stop was asked for.
    bool tick(WorldTransport& transport);
    /// Ticks until the duration is over, a stop, or `after_tick` (called after each tick's
    /// files are flushed) returns false.
    const RunSummary& run(WorldTransport& transport, const std::function<bool()>& after_tick = {});

    const RunSummary& summary() const { return m_summary; }
    const std::vector<Behaviour>& behaviour() const { return m_behaviour; }

private:
    void pace(WorldTransport& transport, Tick k);

    ClockMode m_mode;
    Tick m_total;
    double m_tick_s;
    World& m_world;
    TraceWriter& m_trace;
    FireLog& m_fire_log;
    Clock& m_clock;
    std::optional<Clock::time_point> m_start; ///< the first tick's start, for the realtime deadlines
    std::vector<Behaviour> m_behaviour;       ///< last reported per robot, for the trace and observers
    RunSummary m_summary;
};

} // namespace swarm::world
