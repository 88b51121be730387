#pragma once
// The paper's metrics (Sections 4.2 and 5) computed from per-robot records. Pure: no I/O; the
// edge (run_logs) turns a run directory into these records.
//
// Membership, the switch block and the ready block come from the final chain (the best of the
// robots' final heads by the chain's fork choice), and every milestone is about those blocks: a
// fork that was abandoned later is not a fact of the run (docs/metrics.md).
#include "config/scenario.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::metrics {

using Tick = std::int64_t;

/// From tick `from` on, the robot's head names `block` (a block hash in hex); none: its head has
/// no such block (yet, or any more after a reorg).
struct BlockView {
    Tick from = 0;
    std::optional<std::string> block;
    friend bool operator==(const BlockView&, const BlockView&) = default;
};

/// A place in the common frame, in mm, as the contract holds it.
struct PlaceMm {
    std::int64_t x = 0;
    std::int64_t y = 0;
    friend bool operator==(const PlaceMm&, const PlaceMm&) = default;
};

/// What a final head's contract says about the scenario's fire. Addresses and hashes in hex.
struct FinalFire {
    std::optional<PlaceMm> location;         ///< where it was reported (none: a log from before this key)
    std::optional<std::string> switch_block; ///< the block that turned the A-GLBS switch on
    std::optional<std::string> ready_block;  ///< the block that made the S-GLBS ready
    std::optional<std::int64_t> ready_ms;    ///< the ready block's timestamp
    std::optional<std::int64_t> trigger_ms;  ///< ready_ms + Δt
    std::vector<std::string> r_async;        ///< in confirmation order (empty until switched)
    std::vector<std::string> r_sync;         ///< in arrival order (empty until ready)
    std::vector<std::string> extinguishers;  ///< the first r_est of r_sync
    std::optional<std::string> ready_state;  ///< glbs.ready_on: state: the ready state's digest
    std::optional<std::int64_t> state_ms;    ///< and R_sync's last arrival time in it: the wait's start
    std::optional<std::int64_t> delay_ms;    ///< glbs.imposed_delay: auto: the Δt R_sync chose in it
};

/// A node's last line: its head and what that head says.
struct FinalHead {
    std::uint64_t height = 0;
    std::string head;              ///< hash, hex
    std::uint64_t td = 0;          ///< total difficulty
    std::string address;           ///< the robot's own address: maps the contract's lists to ids
    std::optional<FinalFire> fire; ///< none: the head knows no fire
    std::string genesis;           ///< the chain's genesis hash, hex
};

/// What one robot's event log says.
struct RobotRecord {
    int id = 0;
    /// Every report_fire request: where it said the fire is (none: a log from before that key),
    /// and whether a Byzantine mind made it up (its line names the false_fire deed).
    struct Report {
        Tick tick = 0;
        std::optional<PlaceMm> at;
        bool made_up = false;
        friend bool operator==(const Report&, const Report&) = default;
    };
    std::vector<Report> reports;
    std::optional<Tick> confirm; ///< first confirm_fire request
    std::optional<Tick> arrival; ///< first confirm_arrival request
    std::optional<Tick> first_report() const
    {
        return reports.empty() ? std::nullopt : std::optional<Tick>(reports.front().tick);
    }
    /// Every change of the head's A-GLBS switch block (resp. S-GLBS ready block), in tick order,
    /// each differing from the one before: on which block the robot's head said the switch
    /// turned on, through reorgs.
    std::vector<BlockView> switch_views;
    std::vector<BlockView> ready_views;

    /// What the robot's head said about shooting, from tick `from` on: the ready block's
    /// timestamp (none: not ready) and whether it names this robot an extinguisher. A reorg
    /// can move the ready block or take it away, and the controller follows its head, so the
    /// Δt sweep replays this whole timeline, on whatever fork the robot was.
    struct ShotView {
        Tick from = 0;
        std::optional<std::int64_t> ready_ms;
        bool extinguisher = false;
        /// state_views only: the timestamp of the ready block that brought the state (node/trigger,
        /// trigger_ms()).
        std::int64_t block_ms = 0;
        friend bool operator==(const ShotView&, const ShotView&) = default;
    };
    std::vector<ShotView> shot_views; ///< in tick order, each differing from the one before
    /// glbs.ready_on: state: the same of the ready state the robot held (ready_ms is its
    /// state_ms), which outlives the head's ready block through a reorg; and which state it was.
    std::vector<ShotView> state_views;
    std::vector<BlockView> held_states;
    int reverted = 0;               ///< own transactions reported reverted on a new head chain
    std::optional<FinalHead> final; ///< none: the node did not finish (it was declared dead)
    /// A node started again by hand in the run (issue 10): the tick it rejoined at and the
    /// blocks it reloaded from its store (its restart lines).
    struct Restart {
        Tick tick = 0;
        std::uint64_t reloaded_blocks = 0;
    };
    std::vector<Restart> restarts;
};

/// The world's ground truth (fire.jsonl).
struct FireRecord {
    std::optional<Tick> fire_out;
    std::vector<int> shooters{};
    /// Each robot's first water-on at the patch, by robot id: when its shot counted for the fire.
    std::map<int, Tick> first_water{};
};

struct RunInput {
    std::uint64_t seed = 0;
    int robots = 0;    ///< N, from the config
    double tick = 0.1; ///< s per tick
    GlbsConfig glbs;
    ClockConfig clock;        ///< clock.drift: each robot waits for the trigger on its own clock
    double shot_window = 0.0; ///< fire.shot_window, s
    double period = 2.0;      ///< chain.period, s
    std::vector<RobotRecord> records;
    std::optional<FireRecord> fire; ///< absent: no ground truth for the imposed delay
    std::vector<double> delays;     ///< Δt values to evaluate from this one run
};

/// The records contradict each other or the rules of the chain and the contract (two milestones
/// in an order no run can produce, a final chain that does not fit the config, ...): an error,
/// never a result. `what()` names what contradicts what.
class InconsistentRun : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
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

/// The chain the metrics follow: the best final head.
struct FinalChain {
    std::string head;
    std::uint64_t height = 0;
    std::uint64_t td = 0;
    int robot = 0;    ///< the lowest id whose final head it is
    int holders = 0;  ///< how many robots end on it
    int agreeing = 0; ///< how many robots end on a head with the same switch and ready blocks
    std::optional<std::string> switch_block, ready_block;
    std::optional<double> ready; ///< the ready block's timestamp, s
    std::optional<PlaceMm> fire; ///< where its fire was reported: the place the swarm goes to
    /// A made-up report created that fire (RobotRecord::Report); none: no fire, or a log
    /// without places.
    std::optional<bool> fire_made_up;
};

enum class Failure { none, too_few_robots, fire_not_found, async_not_switched, sync_not_ready, s_glbs_missed };

/// The result.json spelling ("none" is written as null).
std::string_view failure_name(Failure failure);

struct RobotTimes {
    int id = 0;
    std::optional<std::string> address; ///< none: the node did not finish
    bool in_r_async = false;            ///< all three: on the final chain
    bool in_r_sync = false;
    bool extinguisher = false;
    std::optional<double> report, confirm, arrival;
    std::optional<double> async_switched; ///< first time its head held the final switch block
    std::optional<double> sync_ready;     ///< first time its head held the final ready block
    int reverted = 0;
};

/// A node started again by hand during the run (its log's restart line).
struct RestartTimes {
    int robot = 0;
    Tick tick = 0;
    double t = 0.0; ///< s of sim time
    std::uint64_t reloaded_blocks = 0;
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
    /// The run's own Δt: the config's, or under glbs.imposed_delay: auto the one the final chain's
    /// R_sync chose (none before it is ready).
    std::optional<double> imposed_delay;
    bool auto_delay = false;
    std::string trigger = "paper"; ///< glbs.trigger
    FinalChain final_chain;
    Milestones milestones;
    std::optional<double> a_glbs_time, navigation_time, dissemination_time, s_glbs_time;
    /// The paper's trigger: t_s3 ≤ t_s2 + Δt. Another trigger (glbs.trigger) has no Δt: the
    /// first R_est shots came within fire.shot_window (one tick).
    bool criterion = false;
    /// s from the first to the R_est-th robot's first water-on (fire.jsonl): the synchrony of the
    /// shot that could put the fire out; null when fewer than R_est robots shot.
    std::optional<double> shot_spread;
    int shooters = 0;                 ///< robots that turned their water on
    std::optional<bool> ground_truth; ///< null without fire.jsonl
    /// Whether every robot that put the fire out held the final chain's ready block when it shot
    /// (false: the shot came from a fork that lost later). Null unless the fire went out.
    std::optional<bool> shot_on_final_chain;
    /// glbs.ready_on: state only: robots whose held ready state a reorg took away or replaced by
    /// another (a reorg the state could not outlive). Null under ready_on: block.
    std::optional<int> contradicted;
    Failure failure = Failure::none;
    std::vector<RobotTimes> robot_times;
    std::vector<RestartTimes> restarts; ///< by robot, then tick
    /// The paper's trigger only: the Δt sweep replays its trigger, which no other trigger has.
    std::vector<DelayResult> by_delay;
};

/// Every metric of one run; throws InconsistentRun (docs/metrics.md "Errors").
[[nodiscard]] RunMetrics compute_metrics(const RunInput& input);

/// True iff `a` beats `b` by the chain's fork choice (node/chain/fork_choice.hpp).
[[nodiscard]] bool better_head(const FinalHead& a, const FinalHead& b);

/// Δt = from, from+step, ..., to (inclusive, rounded to 1e-9 s so 2.0:30.0:0.1 gives 281 values).
[[nodiscard]] std::vector<double> delay_range(double from, double to, double step);

/// The paper's Table 1 sweep: 2.0 to 30.0 s in steps of 0.1 s.
[[nodiscard]] std::vector<double> default_delays();

/// The tick at which a robot holding the ready chain in time shoots for delay `delay_s`: the
/// first tick whose sim time reaches ready_ms + Δt.
[[nodiscard]] Tick trigger_tick(std::int64_t ready_ms, double delay_s, double tick_s);

} // namespace swarm::metrics
