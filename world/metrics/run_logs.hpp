#pragma once
// The edge of the metrics: reads a run directory's event logs and ground truth into records, and
// writes result.json. Errors name the file and line.
#include "world/metrics/metrics.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace swarm::metrics {

/// Unreadable or malformed input; `what()` reads "<file>:<line>: <reason>".
class LogError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One robot's events (node-K.jsonl text); `name` stands for the file in errors.
[[nodiscard]] RobotRecord parse_robot_events(std::string_view text, int id, const std::string& name);

/// The world's fire.jsonl text.
[[nodiscard]] FireRecord parse_fire_log(std::string_view text, const std::string& name);

/// A whole file's text; throws LogError if it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path);

/// "A:B:STEP" as a list of Δt; throws std::invalid_argument.
[[nodiscard]] std::vector<double> parse_delays(std::string_view spec);

/// result.json for one run.
[[nodiscard]] std::string to_json(const RunMetrics& metrics);

} // namespace swarm::metrics
