#include "run/progress/progress.hpp"

#include "common/json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

namespace swarm::progress {

std::vector<std::string> LineTail::read_new()
{
    std::vector<std::string> lines;
    std::ifstream in(m_path, std::ios::binary);
    if (!in)
        return lines;
    in.seekg(static_cast<std::streamoff>(m_offset));
    std::string chunk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    m_offset += chunk.size();
    m_partial += chunk;
    std::size_t start = 0;
    for (std::size_t end; (end = m_partial.find('\n', start)) != std::string::npos; start = end + 1)
        lines.push_back(m_partial.substr(start, end - start));
    m_partial.erase(0, start);
    return lines;
}

RunFollower::RunFollower(const run::RunDir& dir, int robots, double tick_s)
    : m_tick_s(tick_s), m_trace(dir.trace()), m_fire(dir.fire_log())
{
    for (RobotId id = 0; id < static_cast<RobotId>(robots); ++id)
        m_events.emplace_back(dir.event_log(id));
}

void RunFollower::saw(const std::string& what, double t, RobotId robot, std::vector<Milestone>& out)
{
    if (m_seen.contains(what))
        return;
    // Logs are read one robot after another: the earliest of this read's robots is the first.
    const auto it = std::find_if(out.begin(), out.end(), [&](const Milestone& m) { return m.what == what; });
    if (it == out.end())
        out.push_back(Milestone{t, robot, what});
    else if (t < it->t)
        *it = Milestone{t, robot, what};
}

namespace {

/// The milestones, by the event log's names (node/robot/event_fields.hpp), in GLBS order.
const std::pair<const char*, const char*> event_milestones[] = {
    {"report_fire", "fire reported (t_a1)"},
    {"fire_known", "the fire is on the chain"},
    {"async_switched", "switch block held: navigating to the fire (t_a2)"},
    {"arrived", "arrived at the fire"},
    {"sync_ready", "ready block held (t_s2)"},
    {"extinguisher", "extinguishing"},
};

bool has(const JsonValue* list, const char* name)
{
    if (list == nullptr)
        return false;
    for (const auto& item : list->array)
        if (item.string == name)
            return true;
    return false;
}

} // namespace

std::vector<Milestone> RunFollower::poll()
{
    std::vector<Milestone> out;
    for (const auto& line : m_trace.read_new()) {
        const auto tab = line.find('\t');
        if (tab == 0 || tab == std::string::npos || line[0] < '0' || line[0] > '9')
            continue; // the header
        m_sim_time = std::max(m_sim_time, (std::stod(line.substr(0, tab)) + 1) * m_tick_s);
    }
    for (RobotId id = 0; id < m_events.size(); ++id)
        for (const auto& line : m_events[id].read_new()) {
            if (line.find("\"glbs\"") == std::string::npos && line.find("\"request\"") == std::string::npos)
                continue; // most lines are traffic counts
            JsonValue v;
            try {
                v = parse_json(line);
            } catch (const JsonError&) {
                continue; // the metrics judge the logs; progress only shows what it can read
            }
            const JsonValue* tick = v.find("tick");
            const double t = tick != nullptr ? static_cast<double>(tick->integer) * m_tick_s : 0.0;
            for (const auto& [name, what] : event_milestones)
                if (has(v.find("glbs"), name) || has(v.find("request"), name))
                    saw(what, t, id, out);
        }
    for (const auto& line : m_fire.read_new()) {
        if (line.find("\"fire_out\":true") == std::string::npos)
            continue;
        JsonValue v;
        try {
            v = parse_json(line);
        } catch (const JsonError&) {
            continue;
        }
        const JsonValue* shooters = v.find("shooters");
        const RobotId first =
            shooters != nullptr && !shooters->array.empty() ? static_cast<RobotId>(shooters->array[0].integer) : 0;
        saw("fire out", static_cast<double>(v.find("tick") ? v.find("tick")->integer : 0) * m_tick_s, first, out);
    }
    for (const auto& m : out)
        m_seen.insert(m.what);
    std::stable_sort(out.begin(), out.end(), [](const Milestone& a, const Milestone& b) { return a.t < b.t; });
    return out;
}

std::string status_line(double sim_s, double duration_s, double wall_s, double from_sim_s)
{
    char text[160];
    if (sim_s <= from_sim_s || wall_s <= 0) {
        std::snprintf(text, sizeof text, "t %.1f / %.1f s", sim_s, duration_s);
        return text;
    }
    const double rate = (sim_s - from_sim_s) / wall_s;
    std::snprintf(text, sizeof text, "t %.1f / %.1f s  %.1fx real time  ETA %.0f s", sim_s, duration_s, rate,
                  std::max(0.0, duration_s - sim_s) / rate);
    return text;
}

std::string milestone_line(const Milestone& m)
{
    char text[200];
    std::snprintf(text, sizeof text, "t %.1f s  %s, first robot %u", m.t, m.what.c_str(), m.robot);
    return text;
}

ProgressPrinter::ProgressPrinter(std::FILE* out, bool terminal, std::string prefix, double duration_s)
    : m_out(out), m_terminal(terminal), m_prefix(std::move(prefix)), m_duration(duration_s)
{
}

void ProgressPrinter::update(double sim_s, double wall_s, const std::vector<Milestone>& milestones, double from_sim_s)
{
    // \r\033[K: back to the line's start and clear it, where the status line was drawn.
    const char* clear = m_terminal && m_drawn ? "\r\033[K" : "";
    for (const auto& m : milestones) {
        std::fprintf(m_out, "%s%s%s\n", clear, m_prefix.c_str(), milestone_line(m).c_str());
        clear = "";
    }
    if (m_terminal) {
        std::fprintf(m_out, "%s%s%s", m_drawn ? "\r\033[K" : "", m_prefix.c_str(),
                     status_line(sim_s, m_duration, wall_s, from_sim_s).c_str());
        m_drawn = true;
    } else {
        const int tenths = m_duration > 0 ? static_cast<int>(std::floor(10.0 * sim_s / m_duration + 1e-9)) : 0;
        if (tenths > m_tenths_shown) {
            m_tenths_shown = tenths;
            std::fprintf(m_out, "%s%s\n", m_prefix.c_str(), status_line(sim_s, m_duration, wall_s, from_sim_s).c_str());
        }
    }
    std::fflush(m_out);
}

void ProgressPrinter::finish()
{
    if (m_terminal && m_drawn)
        std::fprintf(m_out, "\n");
    m_drawn = false;
    std::fflush(m_out);
}

} // namespace swarm::progress
