#pragma once
// Helpers for system tests: run launch/swarm.sh in a private namespace, read what a run left.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <vector>

namespace swarm::systest {

struct SwarmRun {
    std::string dir;      ///< the run directory
    std::string shm_left; ///< what remained in the private /dev/shm after the launch script
    int status = -1;      ///< the launch script's exit status
};

/// Starts `argv` (argv[0] a path) in the network and mount namespaces of process `target` (a swarm
/// start_swarm started: its private loopback and /dev/shm), as root can with nsenter; its stdout
/// and stderr go to the file `output`. Returns its pid.
pid_t start_in_namespaces_of(pid_t target, const std::vector<std::string>& argv, const std::string& output);

/// Waits at most `timeout_s` for a process this test started: its exit status (128 + the signal
/// that ended it), or -1 when it is still running (the caller then kills it by its pid).
int wait_for_exit(pid_t pid, double timeout_s);

/// Polls `path` until it contains `text`, at most `timeout_s`; true if it does.
bool wait_for_text(const std::string& path, const std::string& text, double timeout_s);

/// A fresh directory under the build tree for this test's runs.
std::string runs_root(const std::string& test_name);

/// A random DDS domain id, so that concurrent test runs never see each other.
int random_domain();

/// Starts launch/swarm.sh (in its own process group, like a terminal job) and returns its pid.
/// `extra`: more arguments for the script (e.g. {"--links", FILE}).
pid_t start_swarm(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
                  const std::vector<std::string>& extra = {});
/// Waits for a started swarm; fills status and shm_left.
SwarmRun wait_swarm(pid_t pid, const std::string& runs, const std::string& name);
/// start + wait.
SwarmRun run_swarm(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
                   const std::vector<std::string>& extra = {});

/// Runs swarm-sim (in-process, no DDS) into RUNS/NAME; returns its exit status.
int run_sim(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
            const std::vector<std::string>& extra = {});

/// Runs a bash script in one private namespace (a swarm and its neighbours, e.g. a monitor);
/// returns its exit status.
int run_script_in_netns(const std::string& script);

/// A file under the build tree with this content (a link script, say); returns its path.
std::string write_file(const std::string& path, const std::string& content);

/// The lines of a text file.
std::vector<std::string> read_lines(const std::string& path);

std::string read_file(const std::string& path);
bool wait_for_file_lines(const std::string& path, std::size_t lines, double timeout_s);

/// One row of trace.tsv.
struct TraceRow {
    std::uint64_t tick;
    std::uint32_t robot;
    double x, y, theta;
    std::string behaviour;
};
std::vector<TraceRow> read_trace(const std::string& path);

/// The pid of each process the launch script started, from RUN/pids ("node K PID", "world - PID",
/// "monitor - PID"), by "node-K", "world" or "monitor".
std::map<std::string, pid_t> read_pids(const std::string& run_dir);

/// A number or a list of numbers from world-summary.json's text by key (world/io/log_fields.hpp's
/// summary_fields); throws std::runtime_error when the text is not JSON or has no such number(s).
std::vector<double> summary_values(const std::string& json, std::string_view key);

} // namespace swarm::systest
