#pragma once
// The command line every swarmswitch tool shares: --config FILE and --set key=value (repeatable),
// plus the tool's own options, each taking one value.
#include "config/loader.hpp"

#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm {

/// An unknown option or a missing value; main prints the usage and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CommandLine {
    std::string config_path = "config/default.yaml";
    std::vector<ConfigOverride> overrides;
    std::map<std::string, std::string, std::less<>> options; ///< the tool's own, by name ("--id")

    /// The value of a tool option, or `fallback` when it was not given.
    std::string option(std::string_view name, std::string fallback = {}) const;
    /// The value of a tool option that must be given; throws UsageError naming it.
    std::string required(std::string_view name) const;
    /// load_config(config_path, overrides).
    ScenarioConfig load() const { return load_config(config_path, overrides); }
};

/// Parses argv; `options` are the tool's own option names (e.g. {"--run-dir", "--links"}).
/// Throws UsageError for anything else, ConfigError for a malformed --set.
CommandLine parse_command_line(int argc, char** argv, std::initializer_list<std::string_view> options);

} // namespace swarm
