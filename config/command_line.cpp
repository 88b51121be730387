#include "config/command_line.hpp"

#include <algorithm>

namespace swarm {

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

CommandLine parse_command_line(int argc, char** argv, std::initializer_list<std::string_view> options)
{
    CommandLine line;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const bool known =
            arg == "--config" || arg == "--set" || std::find(options.begin(), options.end(), arg) != options.end();
        if (!known)
            throw UsageError("unknown option '" + std::string(arg) + "'");
        if (i + 1 >= argc)
            throw UsageError(std::string(arg) + " needs a value");
        const std::string value = argv[++i];
        if (arg == "--config")
            line.config_path = value;
        else if (arg == "--set")
            line.overrides.push_back(parse_override(value));
        else
            line.options[std::string(arg)] = value;
    }
    return line;
}

} // namespace swarm
