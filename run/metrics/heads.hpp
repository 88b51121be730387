#pragma once
// heads.txt: each robot's final head, read from the last line of its event log. Written by
// swarm-sim after its run and by swarm-metrics --heads after a DDS run, so both give the same
// bytes from the same logs.
#include "run/layout.hpp"

#include <string>

namespace swarm::metrics {

/// One line per robot: "robot K: height H head X" (X: the head hash's first 16 hex digits), or
/// "robot K: no final head (the node did not finish)" when its log is missing or its last line is
/// not a final line (a killed node).
[[nodiscard]] std::string heads_text(const run::RunDir& dir, int robots);

/// Writes heads_text to dir.heads(); throws FileError if it cannot.
void write_heads(const run::RunDir& dir, const std::string& text);

} // namespace swarm::metrics
