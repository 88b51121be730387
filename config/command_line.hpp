#pragma once
// The command line every swarmswitch tool shares: --config FILE and --set key=value (repeatable),
// plus the tool's own options (each taking one value), flags (taking none) and positional
// arguments; --help / -h anywhere asks for the usage. Numbers are read whole and range-checked.
//
// Exit codes, the same for every tool (run_tool): 0 done (or --help), 1 a runtime error (a file,
// the config's values, DDS), 2 a usage error (an unknown option, a missing value, a bad number).
// Tools add their own above 2 (swarm-node: 3 the world went away, 4 no world appeared).
#include "config/loader.hpp"

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm {

/// An unknown option, a missing value or a bad number; main says so, points to --help and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// --help or -h was given: main prints the usage on stdout and exits 0. Not a std::exception,
/// so that no `catch (const std::exception&)` takes it for an error.
struct HelpRequested {};

/// What a tool accepts besides --help.
struct CommandLineSpec {
    std::vector<std::string_view> options;    ///< the tool's own options taking one value ("--id")
    std::vector<std::string_view> flags = {}; ///< options taking none ("--quiet")
    std::size_t max_positionals = 0;          ///< arguments that are not options (swarm-metrics' RUN)
    bool scenario = true;                     ///< --config and --set (tools that load a scenario)
};

struct CommandLine {
    std::string config_path; ///< --config as given (relative to the CWD); empty: default_config_path()
    std::vector<ConfigOverride> overrides;
    std::map<std::string, std::string, std::less<>> options; ///< the tool's own, by name ("--id")
    std::set<std::string, std::less<>> flags;                ///< the flags given
    std::vector<std::string> positionals;

    /// The value of a tool option, or `fallback` when it was not given.
    std::string option(std::string_view name, std::string fallback = {}) const;
    /// The value of a tool option that must be given; throws UsageError naming it.
    std::string required(std::string_view name) const;
    /// Whether a flag was given.
    bool flag(std::string_view name) const { return flags.find(name) != flags.end(); }
    /// A tool option as a whole integer in [lo, hi] (parse_integer); `fallback` when not given,
    /// required when there is none.
    long long integer(std::string_view name, long long lo, long long hi,
                      std::optional<long long> fallback = std::nullopt) const;
    /// A tool option as a finite number in [lo, hi] (parse_number); as integer() otherwise.
    double number(std::string_view name, double lo, double hi, std::optional<double> fallback = std::nullopt) const;
    /// The config file to load: --config, or the shipped default.
    std::string config_file() const { return config_path.empty() ? default_config_path() : config_path; }
    /// load_config(config_file(), overrides).
    ScenarioConfig load() const { return load_config(config_file(), overrides); }

    /// The shipped config/default.yaml, found where the comm profiles are (SWARM_CONFIG_DIR, the
    /// source tree's config/), so that a tool finds it from any directory.
    static std::string default_config_path();
};

/// Parses argv. Throws HelpRequested for --help or -h (before any other complaint), UsageError
/// for anything the spec does not accept, ConfigError for a malformed --set.
CommandLine parse_command_line(int argc, char** argv, const CommandLineSpec& spec);
/// The same, for a tool with only --config, --set and `options` taking one value each.
CommandLine parse_command_line(int argc, char** argv, std::initializer_list<std::string_view> options);

/// `text`, all of it, as an integer in [lo, hi]; otherwise throws UsageError
/// "NAME: 'TEXT' is not an integer in [lo, hi]".
long long parse_integer(std::string_view name, std::string_view text, long long lo, long long hi);
/// `text`, all of it, as a finite number in [lo, hi]; otherwise throws UsageError
/// "NAME: 'TEXT' is not a number in [lo, hi]".
double parse_number(std::string_view name, std::string_view text, double lo, double hi);

/// A tool's main around `body`: HelpRequested prints `usage` on stdout and gives 0; UsageError
/// prints "TOOL: reason" and a pointer to --help on stderr and gives 2; any other exception prints
/// "TOOL: reason" and gives 1. Otherwise what `body` returns.
int run_tool(std::string_view tool, std::string_view usage, const std::function<int()>& body);

} // namespace swarm
