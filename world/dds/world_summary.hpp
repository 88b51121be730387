#pragma once
// RUN/world-summary.json, what swarm-world tells the metrics about a run: above all the robots it
// declared dead, whose logs may end early.
#include "world/dds/world_adapter.hpp"

#include <string>

namespace swarm::world {

/// The file's text: one JSON object and a newline.
[[nodiscard]] std::string summary_json(const RunSummary& summary);

/// Throws FileError when the file cannot be created.
void write_summary(const std::string& path, const RunSummary& summary);

} // namespace swarm::world
