#pragma once
// The edge of the metrics: reads a run directory's event logs and ground truth into records, and
// writes result.json. Errors name the file and line.
#include "run/metrics/metrics.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::metrics {

/// Unreadable or malformed input; `what()` reads "<file>:<line>: <reason>".
class LogError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A run directory that lacks something (a node's final line, the world's summary, ...):
/// `what()` lists what; swarm-metrics --partial accepts it.
class IncompleteRun : public LogError {
public:
    using LogError::LogError;
};

/// One robot's events (node-K.jsonl text); `name` stands for the file in errors. The log must
/// end with its final line and a newline. With `declared_dead` a node killed mid-run may have
/// left no final line and a torn last line (no newline): the torn line is ignored, and
/// `warnings` (when given) says so, naming the file and line. Without it a torn last line is a
/// LogError "<name>:<line>: a torn last line ...". A step's line (one with "t_ms") comes once a
/// tick, and with `tick_ms` > 0 its t_ms must be tick × tick_ms (clock.tick): either is a
/// LogError naming the line.
[[nodiscard]] RobotRecord parse_robot_events(std::string_view text, int id, const std::string& name,
                                             bool declared_dead = false, std::vector<std::string>* warnings = nullptr,
                                             std::int64_t tick_ms = 0);

/// The 1-based number of the torn last line of `text` (one without its newline), or 0.
[[nodiscard]] std::size_t torn_line(std::string_view text);

/// The final head of one event line, or nothing when the line is not a final line (a killed
/// node's last line may be cut short). Throws LogError "<name>:<line_no>: reason" when it is one
/// but malformed.
[[nodiscard]] std::optional<FinalHead> parse_final_line(std::string_view line, const std::string& name,
                                                        std::size_t line_no);

/// The world's fire.jsonl text.
[[nodiscard]] FireRecord parse_fire_log(std::string_view text, const std::string& name);

/// What swarm-metrics reads of world-summary.json.
struct WorldSummary {
    std::uint64_t ticks = 0;  ///< ticks run; 0: the world never started
    bool interrupted = false; ///< stopped before clock.duration (Ctrl-C)
    std::vector<int> dead;    ///< robots declared dead, in order
};

/// world-summary.json's text; a missing "ticks" or "interrupted" reads as 0 / false.
[[nodiscard]] WorldSummary parse_world_summary(std::string_view text, const std::string& name);

/// The robots world-summary.json declares dead.
[[nodiscard]] std::vector<int> parse_dead_robots(std::string_view text, const std::string& name);

/// The chain a run's nodes ran: its genesis hash (hex) and where it was read from, for errors.
struct RunGenesis {
    std::string hash;
    std::string source; ///< "genesis.yaml", or how swarm-sim made it
};

/// Throws LogError naming the first robot whose final line names another genesis than `run`:
/// its log was copied in from another run (the same config and seed make the same genesis and,
/// in lockstep, the same bytes, so only a log that could not be this run's is refused).
void check_genesis(const RunInput& in, const std::string& dir, const RunGenesis& run);

/// A whole file's text; throws LogError if it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path);

/// What a run directory lacks, and who the world declared dead (issue 10, docs/metrics.md
/// "Complete or refused").
struct Completeness {
    std::vector<int> dead;            ///< declared dead by the world: a result, not missing
    std::vector<std::string> missing; ///< each names its file: empty for a complete run
};

/// Everything but the delays from a run directory: events/node-K.jsonl for K = 0..N−1 (all
/// required), fire.jsonl (missing: a warning, no ground truth), world-summary.json (required for
/// a DDS run, told by its genesis.yaml: present, not interrupted, ticks > 0; the robots it
/// declares dead may lack a final line and end in a torn line, each a warning). Whatever is
/// missing goes to `check.missing`; unless `partial`, a run with something missing is an
/// IncompleteRun listing it all. With `partial` a robot that did not finish counts as a dead one
/// does (its events count, its address is unknown).
[[nodiscard]] RunInput read_run(const std::string& dir, const ScenarioConfig& config,
                                std::vector<std::string>& warnings, Completeness& check, bool partial = false);
/// The same, for a run that must be complete.
[[nodiscard]] RunInput read_run(const std::string& dir, const ScenarioConfig& config,
                                std::vector<std::string>& warnings);

/// "A:B:STEP" as a list of Δt; throws std::invalid_argument.
[[nodiscard]] std::vector<double> parse_delays(std::string_view spec);

/// result.json for one run. `dead` (robots the world declared dead) and `warnings` are written
/// only when not empty, `incomplete` (what --partial accepted) only when `partial`: a complete
/// run without dead robots gives the same bytes as before issue 10.
[[nodiscard]] std::string to_json(const RunMetrics& metrics, const Completeness& check = {},
                                  const std::vector<std::string>& warnings = {}, bool partial = false);

} // namespace swarm::metrics
