#pragma once
#include "config/scenario.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace swarm {

/// A config that cannot be used. what() is one line: "FILE:LINE: KEY.PATH: reason".
class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One command-line override, "key.path=value", where value is YAML (e.g. "arena.area=14").
struct ConfigOverride {
    std::string key;
    std::string value;
};

/// Parses "key.path=value"; throws ConfigError naming the argument when it has no '=' or key.
ConfigOverride parse_override(const std::string& argument);

/// Loads, applies overrides, validates. Every key is optional (the defaults are DESIGN.md's),
/// unknown keys, wrong types, out-of-range and inconsistent values are errors.
ScenarioConfig load_config(const std::string& path, const std::vector<ConfigOverride>& overrides = {});

/// Same, from YAML text; `name` stands for the file in error messages.
ScenarioConfig load_config_text(const std::string& text, const std::string& name,
                                const std::vector<ConfigOverride>& overrides = {});

/// The effective config as YAML (every key), for the run directory's snapshot. Loading it gives
/// back the same ScenarioConfig.
std::string to_yaml(const ScenarioConfig& config);

} // namespace swarm
