#include "run/metrics/heads.hpp"

#include "common/whole_file.hpp"

#include "common/file_error.hpp"
#include "run/metrics/run_logs.hpp"

#include <fstream>
#include <optional>

namespace swarm::metrics {

namespace {

/// The last line and its number (1-based; 0 when the file is missing or empty).
std::pair<std::string, std::size_t> last_line(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::string line;
    std::string last;
    std::size_t number = 0;
    while (std::getline(in, line)) {
        last = line;
        ++number;
    }
    return {last, number};
}

/// "height H head X" from the log's final line, or nothing when the node did not write one.
std::optional<std::string> final_head(const std::filesystem::path& log)
{
    const auto [line, number] = last_line(log);
    std::optional<FinalHead> head;
    try {
        head = parse_final_line(line, log.string(), number);
    } catch (const LogError&) {
        return std::nullopt; // a final line cut short: the node did not finish writing it
    }
    if (!head)
        return std::nullopt;
    return "height " + std::to_string(head->height) + " head " + head->head.substr(0, 16);
}

} // namespace

std::string heads_text(const run::RunDir& dir, int robots)
{
    std::string text;
    for (int id = 0; id < robots; ++id) {
        const auto head = final_head(dir.event_log(static_cast<RobotId>(id)));
        text += "robot " + std::to_string(id) + ": " + head.value_or("no final head (the node did not finish)") + "\n";
    }
    return text;
}

void write_heads(const run::RunDir& dir, const std::string& text)
{
    write_whole_file(dir.heads().string(), text, "heads");
}

} // namespace swarm::metrics
