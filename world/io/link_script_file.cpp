#include "world/io/link_script_file.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

namespace swarm::world {

namespace {

[[noreturn]] void fail(const std::string& name, int line, const std::string& why)
{
    throw FileError(name + ":" + std::to_string(line) + ": " + why);
}

Tick parse_tick(const std::string& s, const std::string& name, int line)
{
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
        fail(name, line, "expected a tick number, got '" + s + "'");
    Tick tick = 0;
    if (std::from_chars(s.data(), s.data() + s.size(), tick).ec != std::errc())
        fail(name, line,
             "tick " + s + " is out of range (at most " + std::to_string(std::numeric_limits<Tick>::max()) + ")");
    return tick;
}

} // namespace

LinkScript parse_link_script(const std::string& text, const std::string& name, std::size_t robots)
{
    LinkScript script;
    std::istringstream in(text);
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
        ++line;
        const auto hash = raw.find('#');
        const std::string content = raw.substr(0, hash);
        if (content.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        const auto colon = content.find(':');
        if (colon == std::string::npos)
            fail(name, line, "expected 'FROM-TO: groups'");
        std::string range = content.substr(0, colon);
        range.erase(0, range.find_first_not_of(" \t"));
        range.erase(range.find_last_not_of(" \t") + 1);
        const auto dash = range.find('-');
        if (dash == std::string::npos)
            fail(name, line, "expected a tick range FROM-TO or FROM-");
        LinkScript::Phase phase;
        phase.from = parse_tick(range.substr(0, dash), name, line);
        if (dash + 1 < range.size())
            phase.to = parse_tick(range.substr(dash + 1), name, line);
        if (phase.to < phase.from)
            fail(name, line, "the range ends before it starts");

        std::istringstream groups(content.substr(colon + 1));
        std::string group_text;
        while (std::getline(groups, group_text, '|')) {
            std::istringstream ids(group_text);
            std::vector<RobotId> group;
            std::string word;
            while (ids >> word) {
                if (word == "all") {
                    for (RobotId id = 0; id < robots; ++id)
                        group.push_back(id);
                    continue;
                }
                const Tick id = parse_tick(word, name, line);
                if (id >= robots)
                    fail(name, line, "robot " + word + " does not exist (" + std::to_string(robots) + " robots)");
                group.push_back(static_cast<RobotId>(id));
            }
            phase.groups.push_back(std::move(group));
        }
        script.phases.push_back(std::move(phase));
    }
    return script;
}

LinkScript read_link_script(const std::string& path, std::size_t robots)
{
    std::ifstream in(path);
    if (!in)
        throw FileError(path + ": cannot open");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_link_script(ss.str(), path, robots);
}

} // namespace swarm::world
