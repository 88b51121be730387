#pragma once
// echo --field a.b: one field of a sample's JSON, as `ros2 topic echo --field` prints one.
#include <optional>
#include <string>
#include <string_view>

namespace swarm::monitor {

/// The field at `path` of the JSON object `json` as JSON text: names between dots, and a number
/// for an array's element (`robots.2.pose.x`); nothing when the sample has no such field.
std::optional<std::string> select_field(std::string_view json, std::string_view path);

} // namespace swarm::monitor
