#pragma once
#include "config/scenario.hpp"
#include "msgs/run_scope.hpp"
#include "world/core/world.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/trace_writer.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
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

/// Not every robot came up before clock.startup_timeout.
class StartupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The world's DDS edge: publishes the clock, each robot's sensors, the link mask and the world
/// state; collects actuations; runs the clock in lockstep or realtime mode (README, "Time").
class WorldAdapter {
public:
    /// `run`: the DDS scope of the run (its domain and id), which only its own nodes share.
    WorldAdapter(const ScenarioConfig& config, const dds::RunScope& run, World& world, TraceWriter& trace,
                 FireLog& fire_log);
    ~WorldAdapter();
    WorldAdapter(const WorldAdapter&) = delete;
    WorldAdapter& operator=(const WorldAdapter&) = delete;

    /// Waits for every node, and for `start_gate` to exist when one is named (a recording that must
    /// hold the first tick: launch/swarm.sh --record), then runs clock.duration of sim time (or
    /// until a stop signal). Both waits end at clock.startup_timeout with a StartupError.
    RunSummary run(const std::filesystem::path& start_gate = {});

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace swarm::world
