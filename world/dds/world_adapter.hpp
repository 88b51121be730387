#pragma once
#include "common/clock.hpp"
#include "config/scenario.hpp"
#include "msgs/run_scope.hpp"
#include "world/drive/world_driver.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>

namespace swarm::world {

/// Not every robot came up before clock.startup_timeout.
class StartupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The world's DDS edge, a transport of WorldDriver's ticks: publishes the clock, each robot's
/// sensors, the link mask and the world state; collects actuations, in lockstep or realtime mode
/// (README, "Time").
class WorldAdapter {
public:
    /// `run`: the DDS scope of the run (its domain and id), which only its own nodes share.
    /// `clock` paces realtime ticks and times the start-up and the dead-robot timeouts.
    WorldAdapter(const ScenarioConfig& config, const dds::RunScope& run, World& world, TraceWriter& trace,
                 FireLog& fire_log, Clock& clock = steady_clock());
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
