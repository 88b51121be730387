#include "run/metrics/heads.hpp"

#include "common/json.hpp"
#include "run/metrics/run_logs.hpp"

#include <fstream>
#include <optional>
#include <string_view>

namespace swarm::metrics {

namespace {

std::string last_line(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::string line;
    std::string last;
    while (std::getline(in, line))
        last = line;
    return last;
}

/// "height H head X" from a final line, or nothing.
std::optional<std::string> final_head(const std::string& line)
{
    JsonValue value;
    try {
        value = parse_json(line);
    } catch (const JsonError&) {
        return std::nullopt; // a killed node's unterminated line
    }
    const JsonValue* final = value.find("final");
    const JsonValue* height = final ? final->find("height") : nullptr;
    const JsonValue* head = final ? final->find("head") : nullptr;
    if (!height || height->kind != JsonValue::Kind::integer || !head || head->kind != JsonValue::Kind::string ||
        head->string.size() < 16)
        return std::nullopt;
    return "height " + std::to_string(height->integer) + " head " + head->string.substr(0, 16);
}

} // namespace

std::string heads_text(const run::RunDir& dir, int robots)
{
    std::string text;
    for (int id = 0; id < robots; ++id) {
        const auto head = final_head(last_line(dir.event_log(static_cast<RobotId>(id))));
        text += "robot " + std::to_string(id) + ": " + head.value_or("no final head (the node did not finish)") + "\n";
    }
    return text;
}

void write_heads(const run::RunDir& dir, const std::string& text)
{
    std::ofstream out(dir.heads());
    out << text;
    if (!out.flush())
        throw LogError(dir.heads().string() + ": cannot write");
}

} // namespace swarm::metrics
