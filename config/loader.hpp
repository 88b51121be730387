#pragma once
#include "config/scenario.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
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

/// Loads, applies overrides, validates. Every key is optional (the defaults are config/default.yaml's),
/// unknown keys, wrong types, out-of-range and inconsistent values are errors.
ScenarioConfig load_config(const std::string& path, const std::vector<ConfigOverride>& overrides = {});

/// Same, from YAML text; `name` stands for the file in error messages.
ScenarioConfig load_config_text(const std::string& text, const std::string& name,
                                const std::vector<ConfigOverride>& overrides = {});

/// The effective config as YAML (every key), for the run directory's snapshot. Loading it gives
/// back the same ScenarioConfig.
std::string to_yaml(const ScenarioConfig& config);

/// Each key whose value differs between `a` and `b`, as "key.path: A, not B" (snapshot values).
std::vector<std::string> config_differences(const ScenarioConfig& a, const ScenarioConfig& b);

/// The snapshot's value of key `path`, as to_yaml() writes it; nullopt for a key the loader does
/// not have. What a script asks for instead of reading YAML itself (swarm-world --print).
std::optional<std::string> config_value(const ScenarioConfig& config, std::string_view path);

/// Writes to_yaml(config) to `path` (created or replaced); throws FileError "cannot write PATH".
void write_config_file(const std::string& path, const ScenarioConfig& config);

/// The Fast DDS XML profile that dds.profile names: config/dds/NAME.xml of this project.
std::filesystem::path dds_profile_path(const std::string& name);

/// One key of the config, as the loader's field table has it.
struct ConfigKey {
    std::string path;    ///< "section.key", or "key" for a top-level value
    std::string example; ///< a valid YAML value other than the default, for tests
    bool from_profile;   ///< a comm model key, which a config/comm/ profile gives when the config does not
};

/// Every key the loader reads and to_yaml() writes, in the snapshot's order.
std::vector<ConfigKey> config_keys();

} // namespace swarm
