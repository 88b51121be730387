// swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--force] [--links FILE] [--stop-after-ready S]
//           [--no-metrics] [--no-picture]
// The whole swarm in one process, no DDS: the world core, every robot core, an in-memory bus.
// Writes the same files as a launch/swarm.sh run: config.yaml, trace.tsv, fire.jsonl, arena.json,
// events/node-K.jsonl, heads.txt; then, as launch/swarm.sh does, swarm-metrics (result.json and
// the timeline on stdout) and the run's picture. Progress goes to stderr as it runs. A DIR that
// holds a run already is refused (exit 2) unless --force (run/claim.hpp).
//
// --stop-after-ready S ends the run S s of sim time after t_s2 (the first tick some robot's head
// holds the ready block B of the best chain), or, when later, at the tick by which every member
// of that chain's R_async has held its switch block (t_a3) and R_est members of its R_sync have
// held B (t_s3); at clock.duration if that comes first. With S >= the largest Δt asked of
// swarm-metrics plus a margin for a ready block that a reorg replaces, every Δt's outcome is known
// by then (docs/metrics.md: nothing after the first shot counts); launch/sweep.sh passes
// max(Δt) + its margin. The metrics' final chain is the best head at the stop: a reorg that the
// full duration would have brought later is not seen. Without the option the run and its files
// are exactly those of the full duration.
//
// The run is swarm::sim::run_sim (run/sim/sim_run.hpp); this main parses and prints.
#include "config/command_line.hpp"
#include "config/doubts.hpp"
#include "run/claim.hpp"
#include "run/layout.hpp"
#include "run/progress/progress.hpp"
#include "run/sim/sim_run.hpp"
#include "world/io/link_script_file.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

constexpr const char* usage =
    "usage: swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--force] [--links FILE]\n"
    "                 [--stop-after-ready S] [--no-metrics] [--no-picture]\n"
    "  the whole swarm in one process into DIR, then its metrics (swarm-metrics: result.json and the\n"
    "  timeline; not with --no-metrics) and its picture (launch/picture.py: picture.html, frames/,\n"
    "  timeline.png; not with --no-picture); --config defaults to the shipped config/default.yaml;\n"
    "  a DIR that holds a run is refused unless --force, which replaces what a run wrote there;\n"
    "  S in [0, 1000000] s of sim time. Exit: 0 done, 1 error, 2 usage error.\n";

/// The --stop-after-ready value in ticks (rounded up), or nothing when the option is absent.
std::optional<swarm::Tick> stop_after_ready_ticks(const swarm::CommandLine& args, double tick)
{
    if (!args.options.contains("--stop-after-ready"))
        return std::nullopt;
    const double seconds = args.number("--stop-after-ready", 0.0, 1e6);
    // 1e-9: 40.0 s at 0.1 s/tick is 400 ticks, not 401.
    return static_cast<swarm::Tick>(std::ceil(seconds / tick - 1e-9));
}

/// Runs `argv` to its end; true iff it exited 0.
bool run_to_end(const char* const* argv)
{
    pid_t pid = 0;
    int status = 0;
    return ::posix_spawn(&pid, argv[0], nullptr, nullptr, const_cast<char* const*>(argv), environ) == 0 &&
           ::waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// swarm-metrics (beside this program) on the run: result.json and the timeline, as launch/swarm.sh
/// prints it. A run whose metrics fail is still a run: said, not fatal.
void measure(const swarm::run::RunDir& dir)
{
    const auto metrics = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "swarm-metrics").string();
    const std::string root = dir.root().string();
    const char* argv[] = {metrics.c_str(), root.c_str(), nullptr};
    std::fflush(stdout);
    if (!run_to_end(argv))
        std::fprintf(stderr, "swarm-sim: no metrics of the run: %s %s failed (see above)\n", metrics.c_str(),
                     root.c_str());
}

/// launch/picture.py into the run directory. A run whose picture fails is still a run: said, not fatal.
void draw_picture(const swarm::run::RunDir& dir)
{
    const std::string script = std::string(SWARM_SOURCE_DIR) + "/launch/picture.py";
    const std::string root = dir.root().string();
    // Debian's python3, which has python3-matplotlib (launch/build.sh), as launch/sweep.sh uses.
    const char* argv[] = {"/usr/bin/python3", script.c_str(), root.c_str(), nullptr};
    if (!run_to_end(argv))
        std::fprintf(stderr, "swarm-sim: no picture of the run: %s %s failed (see above)\n", script.c_str(),
                     root.c_str());
}

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-sim", usage, [&] {
        const auto args =
            swarm::parse_command_line(argc, argv,
                                      swarm::CommandLineSpec{.options = {"--run-dir", "--links", "--stop-after-ready"},
                                                             .flags = {"--force", "--no-metrics", "--no-picture"}});
        const swarm::run::RunDir dir(args.required("--run-dir"));
        const std::string links_file = args.option("--links");
        const auto config = args.load();
        swarm::sim::SimOptions options;
        options.stop_after_ready = stop_after_ready_ticks(args, config.clock.tick);
        if (!links_file.empty())
            options.links = swarm::world::read_link_script(links_file, static_cast<std::size_t>(config.swarm.robots));
        // After every input is read: a bad config or links file leaves an old run as it was.
        swarm::run::claim(dir, args.flag("--force"));
        for (const auto& doubt : swarm::glbs_doubts(config))
            std::fprintf(stderr, "swarm-sim: warning: %s\n", doubt.c_str());

        // Progress from the files the run writes, at most five times a wall second (and once at the end).
        swarm::progress::RunFollower follower(dir, config.swarm.robots, config.clock.tick);
        swarm::progress::ProgressPrinter printer(stderr, ::isatty(STDERR_FILENO) == 1,
                                                 "swarm-sim: ", config.clock.duration);
        const auto start = std::chrono::steady_clock::now();
        auto shown = start;
        const auto show = [&] {
            shown = std::chrono::steady_clock::now();
            printer.update(follower.sim_time(), std::chrono::duration<double>(shown - start).count(), follower.poll());
        };
        options.after_tick = [&](swarm::Tick) {
            if (std::chrono::steady_clock::now() - shown >= std::chrono::milliseconds(200))
                show();
        };
        const auto result = swarm::sim::run_sim(config, dir, options);
        show();
        printer.finish();
        const auto total = config.total_ticks();
        std::fprintf(stderr, "swarm-sim: %d robots, %llu ticks in %.2f wall s\n", config.swarm.robots,
                     static_cast<unsigned long long>(result.ticks), result.wall_s);
        if (result.ticks < total)
            std::fprintf(stderr,
                         "swarm-sim: stopped at tick %llu of %llu: t_a3 and t_s3 reached, %s s after the first "
                         "S-GLBS-ready head (tick %llu)\n",
                         static_cast<unsigned long long>(result.ticks), static_cast<unsigned long long>(total),
                         args.option("--stop-after-ready").c_str(),
                         static_cast<unsigned long long>(*result.ready_tick));
        if (!args.flag("--no-metrics"))
            measure(dir);
        if (!args.flag("--no-picture"))
            draw_picture(dir);
        return 0;
    });
}
