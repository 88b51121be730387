#pragma once
// gtest prints a ScenarioConfig that differs as its snapshot, key by key.
#include "config/loader.hpp"

#include <ostream>

namespace swarm {

inline void PrintTo(const ScenarioConfig& config, std::ostream* os) { *os << "\n" << to_yaml(config); }

} // namespace swarm
