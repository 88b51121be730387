#pragma once
// result.json's top-level keys, written by to_json (run/metrics/run_logs.hpp) and read back by
// the sweep: launch/sweep/plan.py takes the keys a complete result always has from
// run/metrics/schema.json, which `swarm-metrics --schema` exports from this table and the line
// records (a test holds the two equal), instead of keeping a list of its own.
#include <string>
#include <string_view>
#include <vector>

namespace swarm::metrics {

namespace result_key {
inline constexpr std::string_view seed = "seed";
inline constexpr std::string_view robots = "robots";
inline constexpr std::string_view imposed_delay = "imposed_delay";
inline constexpr std::string_view auto_delay = "auto_delay"; ///< only under glbs.imposed_delay: auto
inline constexpr std::string_view trigger = "trigger";
inline constexpr std::string_view final_chain = "final_chain";
inline constexpr std::string_view milestones = "milestones";
inline constexpr std::string_view a_glbs_time = "a_glbs_time";
inline constexpr std::string_view navigation_time = "navigation_time";
inline constexpr std::string_view dissemination_time = "dissemination_time";
inline constexpr std::string_view s_glbs_time = "s_glbs_time";
inline constexpr std::string_view success = "success";
inline constexpr std::string_view failure = "failure";
inline constexpr std::string_view per_robot = "per_robot";
inline constexpr std::string_view by_delay = "by_delay";
inline constexpr std::string_view dead = "dead";
inline constexpr std::string_view restarts = "restarts";
inline constexpr std::string_view warnings = "warnings";
inline constexpr std::string_view incomplete = "incomplete";
} // namespace result_key

/// One top-level key: its JSON type, and whether every result.json has it (the rest appear only
/// when they have something to say, so that a complete run keeps its bytes).
struct ResultKey {
    std::string_view name;
    std::string_view type; ///< "integer", "number", "string", "object", "array", "number or null", ...
    bool always = true;
};

/// Every top-level key, in the order to_json writes them.
const std::vector<ResultKey>& result_keys();

/// The run's record schema as JSON: this table under "result.json", and the fields of an event
/// log's and the fire log's lines (their records: node/robot/event_record.hpp,
/// world/io/fire_record.hpp). What `swarm-metrics --schema` prints and run/metrics/schema.json
/// holds.
std::string schema_json();

} // namespace swarm::metrics
