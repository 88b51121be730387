// Fuzz target: the config loader (config/loader). The input is YAML text, then, after each NUL
// byte, one --set override ("key.path=value"). Invariants (config/loader.hpp):
// - parse_override and load_config_text either give a value or throw ConfigError; nothing else
//   escapes;
// - a ConfigError is one line, "WHERE: KEY.PATH: reason", where WHERE is the file with a line
//   within the text ("fuzz.yaml:LINE"; the file alone for a rule between keys none of which was
//   given), the --set override it came from, or the comm profile file it read;
// - a config it accepts is written by to_yaml() as a snapshot that loads back to the same config
//   and the same text;
// - robot::run_chain throws only for a config the loader refuses (docs/decisions.md): an accepted
//   config gives a usable genesis.
#include "fuzz_check.hpp"

#include "config/loader.hpp"
#include "config/yaml_read.hpp"
#include "node/robot/run_chain.hpp"

#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::fuzz {
namespace {

const std::string file_name = "fuzz.yaml";

bool is_digits(std::string_view s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos; }

std::size_t lines_of(std::string_view text)
{
    std::size_t n = 1;
    for (const char c : text)
        n += c == '\n' || c == '\r';
    return n;
}

// "WHERE: PATH: REASON" with a WHERE this input can have produced.
void check_message(const std::string& message, std::string_view text, const std::vector<ConfigOverride>& overrides)
{
    const auto require = [&](bool ok, std::string_view what) {
        fuzz::require(ok, std::string(what) + ", got: " + message);
    };
    require(message.find('\n') == std::string::npos && message.find('\r') == std::string::npos,
            "a ConfigError is one line");
    std::size_t rest = std::string::npos;
    if (message.rfind(file_name, 0) == 0) {
        std::size_t at = file_name.size();
        if (message.compare(at, 1, ":") == 0 && message.compare(at, 2, ": ") != 0) {
            const std::size_t end = message.find(": ", at + 1);
            require(end != std::string::npos, "a ConfigError goes on after FILE:LINE");
            const std::string_view line(message.data() + at + 1, end - at - 1);
            require(is_digits(line), "FILE:LINE has a number for LINE");
            const auto n = std::stoull(std::string(line.substr(0, 9)));
            require(n >= 1 && n <= lines_of(text), "the line of a ConfigError is a line of the text");
            at = end;
        }
        rest = at;
    } else if (message.rfind("--set ", 0) == 0) {
        // The override it came from, as the message spells it (on one line).
        for (const auto& o : overrides) {
            const std::string label = yaml::one_line("--set " + o.key + "=" + o.value);
            if (message.rfind(label, 0) == 0 && message.compare(label.size(), 2, ": ") == 0)
                rest = label.size();
        }
    } else if (message.find("/comm/") != std::string::npos) {
        rest = message.find(": "); // the profile file (its name has no ": ")
    }
    require(rest != std::string::npos && message.compare(rest, 2, ": ") == 0,
            "a ConfigError starts with the file, its line or the override");
    // "WHERE: : reason" would name no key. A name that itself starts with ": " (a quoted YAML key,
    // an override's key) reads the same, so only those inputs are let through.
    bool colon_names = text.find("\": ") != std::string_view::npos || text.find("': ") != std::string_view::npos;
    for (const auto& o : overrides)
        colon_names = colon_names || o.key.rfind(":", 0) == 0;
    const std::size_t path_end = message.find(": ", rest + 2 + (colon_names ? 1 : 0));
    require(path_end != std::string::npos && path_end > rest + 2, "a ConfigError names a key path");
    require(path_end + 2 < message.size(), "a ConfigError gives a reason");
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm;
    using namespace swarm::fuzz;
    const std::string_view input = as_text(data, size);
    const std::size_t nul = input.find('\0');
    const std::string text(input.substr(0, nul));
    std::vector<std::string> arguments;
    for (std::size_t at = nul; at != std::string_view::npos;) {
        const std::size_t next = input.find('\0', at + 1);
        arguments.emplace_back(input.substr(at + 1, next == std::string_view::npos ? next : next - at - 1));
        at = next;
    }

    std::vector<ConfigOverride> overrides;
    for (const auto& a : arguments) {
        try {
            overrides.push_back(parse_override(a));
        } catch (const ConfigError& e) {
            // parse_override names the whole argument: "--set ARGUMENT: reason", on one line.
            const std::string message = e.what();
            require(message.find('\n') == std::string::npos && message.find('\r') == std::string::npos,
                    "a ConfigError is one line");
            require(message.rfind("--set ", 0) == 0 && message.find(": ") != std::string::npos,
                    "parse_override's ConfigError names the argument");
            return 0;
        }
    }
    ScenarioConfig config;
    try {
        config = load_config_text(text, file_name, overrides);
    } catch (const ConfigError& e) {
        check_message(e.what(), text, overrides);
        return 0;
    } catch (const std::exception& e) {
        require(false, std::string("only ConfigError escapes the loader, got: ") + e.what());
    } catch (...) {
        require(false, "only ConfigError escapes the loader, got a non-std exception");
    }

    const std::string snapshot = to_yaml(config);
    try {
        const ScenarioConfig again = load_config_text(snapshot, "snapshot.yaml");
        require(again == config, "the snapshot loads back to the same config");
        require(to_yaml(again) == snapshot, "the snapshot of the snapshot is the same text");
    } catch (const ConfigError& e) {
        require(false, std::string("the snapshot of an accepted config loads, got: ") + e.what());
    }

    // One robot is enough to see the genesis the config gives (its keys only multiply).
    ScenarioConfig one = config;
    one.swarm.robots = 1;
    try {
        (void)robot::run_chain(one);
    } catch (const std::exception& e) {
        require(false, std::string("run_chain accepts what the loader accepts, got: ") + e.what());
    }
    return 0;
}
