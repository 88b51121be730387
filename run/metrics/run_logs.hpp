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

/// One robot's events (node-K.jsonl text); `name` stands for the file in errors. The log must
/// end with its final line, unless `declared_dead`: then a node killed mid-run may have left no
/// final line and an unterminated last line, which is ignored.
[[nodiscard]] RobotRecord parse_robot_events(std::string_view text, int id, const std::string& name,
                                             bool declared_dead = false);

/// The final head of one event line, or nothing when the line is not a final line (a killed
/// node's last line may be cut short). Throws LogError "<name>:<line_no>: reason" when it is one
/// but malformed.
[[nodiscard]] std::optional<FinalHead> parse_final_line(std::string_view line, const std::string& name,
                                                        std::size_t line_no);

/// The world's fire.jsonl text.
[[nodiscard]] FireRecord parse_fire_log(std::string_view text, const std::string& name);

/// The robots world-summary.json declares dead.
[[nodiscard]] std::vector<int> parse_dead_robots(std::string_view text, const std::string& name);

/// A whole file's text; throws LogError if it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path);

/// Everything but the delays from a run directory: events/node-K.jsonl for K = 0..N−1 (all
/// required), fire.jsonl (missing: a warning, no ground truth), world-summary.json (when
/// present, the robots it declares dead may lack a final line; each is a warning).
[[nodiscard]] RunInput read_run(const std::string& dir, const ScenarioConfig& config,
                                std::vector<std::string>& warnings);

/// "A:B:STEP" as a list of Δt; throws std::invalid_argument.
[[nodiscard]] std::vector<double> parse_delays(std::string_view spec);

/// result.json for one run.
[[nodiscard]] std::string to_json(const RunMetrics& metrics);

} // namespace swarm::metrics
