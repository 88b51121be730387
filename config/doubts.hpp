#pragma once
// What a valid config cannot do (issue 24): a run that still makes sense, for a test of the chain
// or the motion, but whose GLBS cannot complete. Said before the run starts, so that nobody
// waits for a switch the config rules out; a config the programs cannot run is a ConfigError.
#include "config/scenario.hpp"

#include <string>
#include <vector>

namespace swarm {

/// One line per reason the config's GLBS cannot complete, worded for a user (empty: none known).
std::vector<std::string> glbs_doubts(const ScenarioConfig& config);

} // namespace swarm
