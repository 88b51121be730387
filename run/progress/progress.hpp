#pragma once
// Progress while a run runs: a follower reads the run directory's files as the world and the
// nodes write them (each flushed every tick), and a printer shows sim time over duration, wall
// rate, ETA and the GLBS milestones as they happen: on a terminal one line redrawn in place, on
// a pipe plain lines. swarm-progress (launch/swarm.sh) and swarm-sim use both.
#include "run/layout.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace swarm::progress {

/// The first time any robot did something the GLBS hinges on (docs/metrics.md's names).
struct Milestone {
    double t = 0;      ///< sim time, s
    RobotId robot = 0; ///< the robot that did it first (for fire_out: the first shooter)
    std::string what;  ///< "fire reported (t_a1)", ...
};

/// The complete lines appended to a file since the last read (none while it does not exist).
class LineTail {
public:
    explicit LineTail(std::filesystem::path path) : m_path(std::move(path)) {}
    std::vector<std::string> read_new();

private:
    std::filesystem::path m_path;
    std::uint64_t m_offset = 0;
    std::string m_partial;
};

/// Follows one run directory.
class RunFollower {
public:
    RunFollower(const run::RunDir& dir, int robots, double tick_s);
    /// Reads what was appended; returns the milestones first seen, oldest first.
    std::vector<Milestone> poll();
    /// The sim time the world's trace has reached (the end of its last complete tick).
    double sim_time() const { return m_sim_time; }

private:
    void saw(const std::string& what, double t, RobotId robot, std::vector<Milestone>& out);
    double m_tick_s;
    double m_sim_time = 0;
    LineTail m_trace;
    LineTail m_fire;
    std::vector<LineTail> m_events;
    std::set<std::string> m_seen;
};

/// "t 45.2 / 90.0 s  3.1x real time  ETA 14 s": the rate of the sim time since `from_sim_s`
/// over the `wall_s` it took; no rate or ETA before any passed.
std::string status_line(double sim_s, double duration_s, double wall_s, double from_sim_s = 0.0);
/// "t 12.3 s  fire reported (t_a1) by robot 4"
std::string milestone_line(const Milestone& m);

class ProgressPrinter {
public:
    /// `terminal`: redraw one status line in place; otherwise a status line every tenth of the
    /// duration. Every line starts with `prefix` ("swarm-sim: ").
    ProgressPrinter(std::FILE* out, bool terminal, std::string prefix, double duration_s);
    /// `wall_s`: wall time since the sim time was `from_sim_s`.
    void update(double sim_s, double wall_s, const std::vector<Milestone>& milestones, double from_sim_s = 0.0);
    /// Ends the status line on a terminal.
    void finish();

private:
    std::FILE* m_out;
    bool m_terminal;
    std::string m_prefix;
    double m_duration;
    int m_tenths_shown = 0;
    bool m_drawn = false;
};

} // namespace swarm::progress
