// swarm-progress --run-dir DIR [--seconds S] [--world-pid PID]
// Follows a run directory while its run runs and shows, on stderr, sim time over duration, wall
// rate, ETA and the GLBS milestones as they happen (run/progress/progress.hpp): redrawn in place
// on a terminal, plain lines on a pipe. Ends when the world has written its summary, when the
// world process PID is gone (a killed world writes no summary), when the process that started it
// is gone, after S wall s (0, the default: no limit), or on SIGINT/SIGTERM. launch/swarm.sh runs it.
#include "config/command_line.hpp"
#include "run/progress/progress.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <optional>
#include <thread>
#include <unistd.h>

namespace {

constexpr const char* usage =
    "usage: swarm-progress --run-dir DIR [--seconds S] [--world-pid PID]\n"
    "  shows a running run's progress on stderr; S in [0, 1000000] wall s (0: until the world has\n"
    "  written its summary, or its process PID or this one's parent is gone). Exit: 0 done, 1 error,\n"
    "  2 usage error.\n";

/// True while process `pid` exists (a zombie counts: its parent has not reaped it yet).
bool alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

std::atomic<bool> stop{false};

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-progress", usage, [&] {
        const auto args = swarm::parse_command_line(
            argc, argv,
            swarm::CommandLineSpec{.options = {"--run-dir", "--seconds", "--world-pid"}, .scenario = false});
        const swarm::run::RunDir dir(args.required("--run-dir"));
        const double seconds = args.number("--seconds", 0.0, 1e6, 0.0);
        // 0: none given.
        const auto world = static_cast<pid_t>(args.integer("--world-pid", 1, 4'194'304, 0));
        const pid_t parent = ::getppid();
        const auto config = swarm::load_config(dir.config().string());
        std::signal(SIGINT, [](int) { stop = true; });
        std::signal(SIGTERM, [](int) { stop = true; });

        swarm::progress::RunFollower follower(dir, config.swarm.robots, config.clock.tick);
        swarm::progress::ProgressPrinter printer(stderr, ::isatty(STDERR_FILENO) == 1,
                                                 "swarm.sh: ", config.clock.duration);
        using Clock = std::chrono::steady_clock;
        const auto begun = Clock::now();
        // The rate counts from the first sim time this follower saw, which may be well past 0
        // (a fast run, or a follower that started late): from 0 it read 118750000x once.
        std::optional<Clock::time_point> first_seen;
        double first_sim = 0.0;
        const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
        for (;;) {
            const bool ended = std::filesystem::exists(dir.world_summary());
            const auto milestones = follower.poll();
            if (!first_seen && follower.sim_time() > 0) {
                first_seen = Clock::now();
                first_sim = follower.sim_time();
            }
            printer.update(follower.sim_time(), first_seen ? since(*first_seen) : 0.0, milestones, first_sim);
            // A launcher killed with -9 takes no child with it: nobody else would end this one.
            const bool orphaned = ::getppid() != parent || (world != 0 && !alive(world));
            if (ended || orphaned || stop || (seconds > 0 && since(begun) >= seconds))
                break;
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
        printer.finish();
        return 0;
    });
}
