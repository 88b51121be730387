#pragma once
// One in-process run into a run directory: what swarm-sim does between parsing its arguments and
// printing its summary, as a library so that tests run whole scenarios without a subprocess.
// Writes config.yaml, trace.tsv, fire.jsonl, events/node-K.jsonl and heads.txt, the same files
// (and bytes) as a launch/swarm.sh run of the same config.
#include "config/scenario.hpp"
#include "run/layout.hpp"
#include "run/sim/in_process_swarm.hpp"
#include "world/core/link_script.hpp"

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace swarm::sim {

struct SimOptions {
    /// The scripted link mask (swarm-sim --links), instead of the one the world computes.
    std::optional<world::LinkScript> links;
    /// swarm-sim --stop-after-ready, in ticks: end the run this long after t_s2, or when later
    /// once t_a3 and t_s3 are reached (see Outcome); at clock.duration if that comes first.
    /// Without it the run and its files are exactly those of the full duration.
    std::optional<Tick> stop_after_ready;
    /// Called after each tick's files are flushed, with the ticks run so far (swarm-sim's progress).
    std::function<void(Tick)> after_tick;
};

struct SimResult {
    Tick ticks = 0;    ///< ticks run: config.total_ticks() unless stopped after readiness
    double wall_s = 0; ///< wall time of the tick loop
    /// With stop_after_ready: the first tick some robot's head held the best chain's ready block
    /// (t_s2), as of the last tick run.
    std::optional<Tick> ready_tick;
};

/// Runs `config` into `dir` (created if missing). Throws std::runtime_error (or a subclass) when
/// a file cannot be written or the config gives no valid chain.
SimResult run_sim(const ScenarioConfig& config, const run::RunDir& dir, const SimOptions& options = {});

/// What --stop-after-ready waits for, judged on the chain swarm-metrics will call final if the
/// run ends now (docs/metrics.md, "The final chain": the best of the robots' heads by the fork
/// choice): its ready block B held by some robot (t_s2), every member of its R_async having held
/// its switch block S (t_a3) and R_est members of its R_sync having held B (t_s3). Checked every
/// tick, since a reorg can change S, B and the lists.
class Outcome {
public:
    Outcome(const InProcessSwarm& swarm, const GlbsConfig& glbs);

    /// After tick `tick`: true when all three milestones are reached on the current best chain.
    bool update(const InProcessSwarm& swarm, Tick tick);
    /// The first tick some robot held the best chain's ready block (t_s2), when it has one.
    std::optional<Tick> ready_tick() const { return m_ready_tick; }

private:
    bool held(const chain::Address& robot, const chain::Hash& block) const;

    std::map<chain::Address, RobotId> m_ids;
    std::vector<std::set<chain::Hash>> m_held; ///< every switch and ready block each robot's head named
    std::map<chain::Hash, Tick> m_first_held;
    std::optional<Tick> m_ready_tick;
    std::size_t m_r_est;
};

} // namespace swarm::sim
