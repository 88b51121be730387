#pragma once
// The paper's metrics (Sections 4.2 and 5) computed from per-robot records. Pure: no I/O; the
// edge (run_logs) turns a run directory into these records.
#include "config/scenario.hpp"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::metrics {

using Tick = std::int64_t;

/// What one robot's event log says: the first tick of each fact (a fact may reappear after a
/// reorg; only the first time counts).
struct RobotRecord {
    int id = 0;
    std::optional<Tick> report;         ///< first report_fire request
    std::optional<Tick> confirm;        ///< first confirm_fire request
    std::optional<Tick> arrival;        ///< first confirm_arrival request
    std::optional<Tick> async_switched; ///< first tick its head holds the A-GLBS switch
    std::optional<Tick> sync_ready;     ///< first tick its head holds the S-GLBS-ready block
    bool in_r_async = false;
    bool in_r_sync = false;
    bool extinguisher = false;
    std::optional<std::int64_t> ready_ms;   ///< ready block timestamp, on the first sync_ready line
    std::optional<std::int64_t> trigger_ms; ///< trigger time, same line

    /// What the robot's head said about shooting, from tick `from` on: the ready block's
    /// timestamp (none: not ready) and whether it names this robot an extinguisher. A reorg
    /// can move the ready block or take it away, and the controller follows its head, so the
    /// Δt sweep replays this whole timeline, not just the first ready.
    struct ShotView {
        Tick from = 0;
        std::optional<std::int64_t> ready_ms;
        bool extinguisher = false;
        friend bool operator==(const ShotView&, const ShotView&) = default;
    };
    std::vector<ShotView> shot_views; ///< in tick order, each differing from the one before
};

/// The world's ground truth (fire.jsonl).
struct FireRecord {
    std::optional<Tick> fire_out;
    std::vector<int> shooters;
};

struct RunInput {
    std::uint64_t seed = 0;
    int robots = 0;     ///< N, from the config
    double tick = 0.1;  ///< s per tick
    GlbsConfig glbs;
    std::vector<RobotRecord> records;
    std::optional<FireRecord> fire; ///< absent: no ground truth for the imposed delay
    std::vector<double> delays;     ///< Δt values to evaluate from this one run
};

/// A time in s of sim time and the robot it is about (null when not reached).
struct Milestone {
    std::optional<double> time;
    std::optional<int> robot;
};

struct Milestones {
    Milestone t_a1, t_a2, t_a3, t_s1, t_s2, t_s3;
    std::optional<double> trigger; ///< s
};

enum class Failure { none, too_few_robots, fire_not_found, async_not_switched, sync_not_ready, s_glbs_missed };

/// The result.json spelling ("none" is written as null).
std::string_view failure_name(Failure failure);

struct RobotTimes {
    int id = 0;
    bool in_r_async = false;
    bool in_r_sync = false;
    bool extinguisher = false;
    std::optional<double> report, confirm, async_switched, arrival, sync_ready;
};

/// One imposed delay evaluated on this run.
struct DelayResult {
    double delay = 0.0;
    bool criterion = false;    ///< t_s3 ≤ t_s2 + Δt
    bool ground_truth = false; ///< every extinguisher would shoot in the same tick
    std::optional<double> s_glbs_time;
};

struct RunMetrics {
    std::uint64_t seed = 0;
    int robots = 0;
    double imposed_delay = 0.0;
    Milestones milestones;
    std::optional<double> a_glbs_time, navigation_time, dissemination_time, s_glbs_time;
    bool criterion = false;
    std::optional<bool> ground_truth; ///< null without fire.jsonl
    Failure failure = Failure::none;
    std::vector<RobotTimes> robot_times;
    std::vector<DelayResult> by_delay;
};

/// Every metric of one run.
[[nodiscard]] RunMetrics compute_metrics(const RunInput& input);

/// Δt = from, from+step, ..., to (inclusive, rounded to 1e-9 s so 2.0:30.0:0.1 gives 281 values).
[[nodiscard]] std::vector<double> delay_range(double from, double to, double step);

/// The paper's Table 1 sweep: 2.0 to 30.0 s in steps of 0.1 s.
[[nodiscard]] std::vector<double> default_delays();

/// The tick at which a robot holding the ready chain in time shoots for delay `delay_s`: the
/// first tick whose sim time reaches ready_ms + Δt.
[[nodiscard]] Tick trigger_tick(std::int64_t ready_ms, double delay_s, double tick_s);

} // namespace swarm::metrics
