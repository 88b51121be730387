#pragma once
// The config of a run a process joins: the run directory's snapshot (RunDir::config()), which
// launch/swarm.sh validated once and gave every process. A world or node of the run never runs
// another experiment: a --config or --set that contradicts the snapshot is refused, naming
// each key (issue 10, finding 7).
#include "config/command_line.hpp"
#include "config/scenario.hpp"
#include "run/layout.hpp"

namespace swarm::run {

/// The snapshot in `dir`; throws ConfigError when `args` give a --config (with its --set) or a
/// --set (on the snapshot) whose effective config differs from it ("KEY: SNAPSHOT, not GIVEN"
/// for each key).
ScenarioConfig join_run_config(const CommandLine& args, const RunDir& dir);

} // namespace swarm::run
