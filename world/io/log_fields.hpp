#pragma once
// The field names of the world's ground truth files, fire.jsonl and world-summary.json. The
// world writes them and the metrics (run/metrics/run_logs.cpp) read them: one spelling.
#include <string_view>

namespace swarm::world::fire_fields {

inline constexpr std::string_view tick = "tick";
inline constexpr std::string_view water_on = "water_on"; ///< robots that turned their water on
inline constexpr std::string_view at_patch = "at_patch"; ///< robots whose water reached the fire
inline constexpr std::string_view fire_out = "fire_out"; ///< true, on the line of the tick it went out
inline constexpr std::string_view shooters = "shooters"; ///< with fire_out: the robots that put it out

} // namespace swarm::world::fire_fields

namespace swarm::world::summary_fields {

inline constexpr std::string_view ticks = "ticks";
inline constexpr std::string_view acknowledged = "acknowledged";
inline constexpr std::string_view dead = "dead"; ///< robots declared dead, in order
inline constexpr std::string_view died_at = "died_at";
inline constexpr std::string_view restarts = "restarts"; ///< [{robot, tick}], only when a node restarted
inline constexpr std::string_view robot = "robot";
inline constexpr std::string_view tick = "tick";
inline constexpr std::string_view invalid_actuations = "invalid_actuations";
inline constexpr std::string_view wall_seconds = "wall_seconds";
inline constexpr std::string_view interrupted = "interrupted";

} // namespace swarm::world::summary_fields
