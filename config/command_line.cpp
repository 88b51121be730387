#include "config/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <system_error>

namespace swarm {

namespace {

bool contains(const std::vector<std::string_view>& names, std::string_view name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

/// A bound as a reader expects it: 1000000, 0.5, 1e+300.
std::string bound_text(double v)
{
    char buf[64];
    if (std::abs(v) < 1e15 && v == std::floor(v))
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string range_text(double lo, double hi) { return "[" + bound_text(lo) + ", " + bound_text(hi) + "]"; }

} // namespace

std::string CommandLine::option(std::string_view name, std::string fallback) const
{
    const auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
}

std::string CommandLine::required(std::string_view name) const
{
    const auto it = options.find(name);
    if (it == options.end())
        throw UsageError(std::string(name) + " is required");
    return it->second;
}

long long CommandLine::integer(std::string_view name, long long lo, long long hi,
                               std::optional<long long> fallback) const
{
    if (fallback && options.find(name) == options.end())
        return *fallback;
    return parse_integer(name, required(name), lo, hi);
}

double CommandLine::number(std::string_view name, double lo, double hi, std::optional<double> fallback) const
{
    if (fallback && options.find(name) == options.end())
        return *fallback;
    return parse_number(name, required(name), lo, hi);
}

std::string CommandLine::default_config_path() { return std::string(SWARM_CONFIG_DIR) + "/default.yaml"; }

CommandLine parse_command_line(int argc, char** argv, const CommandLineSpec& spec)
{
    CommandLine line;
    // The first complaint waits until the whole line is seen: --help anywhere wins over it.
    std::exception_ptr first_error;
    const auto complain = [&](const std::string& what) {
        if (!first_error)
            first_error = std::make_exception_ptr(UsageError(what));
    };
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--help" || arg == "-h")
            throw HelpRequested{};
        const bool shared = spec.scenario && (arg == "--config" || arg == "--set");
        if (contains(spec.flags, arg)) {
            line.flags.emplace(arg);
            continue;
        }
        if (!shared && !contains(spec.options, arg)) {
            if (arg.size() > 1 && arg[0] == '-')
                complain("unknown option '" + std::string(arg) + "'");
            else if (line.positionals.size() >= spec.max_positionals)
                complain("unexpected argument '" + std::string(arg) + "'");
            else
                line.positionals.emplace_back(arg);
            continue;
        }
        if (i + 1 >= argc) {
            complain(std::string(arg) + " needs a value");
            continue;
        }
        const std::string value = argv[++i];
        if (value == "--help" || value == "-h")
            throw HelpRequested{};
        if (first_error)
            continue;
        if (arg == "--config")
            line.config_path = value;
        else if (arg == "--set") {
            try {
                line.overrides.push_back(parse_override(value));
            } catch (const ConfigError&) {
                first_error = std::current_exception();
            }
        } else
            line.options[std::string(arg)] = value;
    }
    if (first_error)
        std::rethrow_exception(first_error);
    return line;
}

CommandLine parse_command_line(int argc, char** argv, std::initializer_list<std::string_view> options)
{
    return parse_command_line(argc, argv, CommandLineSpec{.options = options});
}

long long parse_integer(std::string_view name, std::string_view text, long long lo, long long hi)
{
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || v < lo || v > hi)
        throw UsageError(std::string(name) + ": '" + std::string(text) + "' is not an integer in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

double parse_number(std::string_view name, std::string_view text, double lo, double hi)
{
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v) || !(v >= lo) ||
        !(v <= hi))
        throw UsageError(std::string(name) + ": '" + std::string(text) + "' is not a number in " + range_text(lo, hi));
    return v;
}

int run_tool(std::string_view tool, std::string_view usage, const std::function<int()>& body)
{
    const std::string name(tool);
    try {
        return body();
    } catch (const HelpRequested&) {
        std::fwrite(usage.data(), 1, usage.size(), stdout);
        return 0;
    } catch (const UsageError& e) {
        // The message and where the usage is, as GNU and ROS 2 tools do: the whole usage would
        // bury the one line that says what was wrong.
        std::fprintf(stderr, "%s: %s\nRun '%s --help' for the usage.\n", name.c_str(), e.what(), name.c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
        return 1;
    }
}

} // namespace swarm
