// Logs that survive a crash and runs that are complete or refused (issue 10), with the real
// processes: a node killed with SIGKILL at a random tick, a world and nodes on a full disk.
#include "run/metrics/run_logs.hpp"
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <signal.h>

namespace swarm::systest {
namespace {

std::vector<std::string> small_swarm(int robots, double duration, std::uint64_t seed)
{
    return {"swarm.robots=" + std::to_string(robots),        "arena.area=2",
            "clock.duration=" + std::to_string(duration),    "seed=" + std::to_string(seed),
            "dds.domain=" + std::to_string(random_domain()), "clock.dead_robot_timeout=1.5"};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Durable, AKillNineAtARandomTickLeavesAWholeLineLogAndAResultNamingTheDeadRobot)
{
    const char* given = std::getenv("SWARM_KILL_SEED");
    const unsigned seed = given ? static_cast<unsigned>(std::stoul(given)) : std::random_device{}();
    std::printf("kill -9 seed %u (SWARM_KILL_SEED=%u reruns it)\n", seed, seed);
    std::mt19937 rng(seed);
    const int robots = 4;
    const int victim = std::uniform_int_distribution<int>(0, robots - 1)(rng);
    const int at_tick = std::uniform_int_distribution<int>(40, 130)(rng);
    std::printf("killing robot %d at tick %d\n", victim, at_tick);

    const auto runs = runs_root("kill_nine");
    // 60 s of sim time: an unloaded machine runs 4 robots at ~2 ms a tick, so the run must outlast
    // the kill (a tick from 40 to 130, noticed by polling the trace) by hundreds of ticks.
    const double duration = 60.0;
    const auto pid = start_swarm(runs, "run", small_swarm(robots, duration, 3));
    const auto dir = runs + "/run";
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + static_cast<std::size_t>(robots * at_tick), 60.0));
    const auto pids = read_pids(dir);
    const std::string node = "node-" + std::to_string(victim);
    ASSERT_EQ(pids.count(node), 1u);
    ASSERT_EQ(kill(pids.at(node), SIGKILL), 0);
    const auto run = wait_swarm(pid, runs, "run");
    EXPECT_EQ(run.status, 0) << read_file(dir + "/logs/world.log");

    // Every line the node wrote is whole, and nothing it wrote before its last tick is lost:
    // its log is a prefix of the same robot's log in the same run without the kill (swarm-sim's
    // event logs are byte-identical to a DDS run's), holding every line of the ticks before the
    // last one it acknowledged (the kill may fall between its acknowledgement and its flush).
    const std::string log = dir + "/events/" + node + ".jsonl";
    const std::string text = read_file(log);
    EXPECT_EQ(metrics::torn_line(text), 0u) << "lines are written whole, one write per tick";
    const auto record = metrics::parse_robot_events(text, victim, log, true);
    EXPECT_FALSE(record.final.has_value());
    ASSERT_EQ(run_sim(runs, "sim", small_swarm(robots, duration, 3)), 0);
    const std::string whole = read_file(runs + "/sim/events/" + node + ".jsonl");
    EXPECT_EQ(whole.substr(0, text.size()), text) << "not a prefix of the unkilled robot's log";
    const auto acked = summary_values(read_file(dir + "/world-summary.json"), "acknowledged");
    ASSERT_EQ(acked.size(), static_cast<std::size_t>(robots));
    const auto kept = static_cast<long>(acked[static_cast<std::size_t>(victim)]) - 1; // ticks 0 .. kept-1 flushed
    std::size_t must = 0;
    for (const auto& line : read_lines(runs + "/sim/events/" + node + ".jsonl")) {
        if (std::stol(line.substr(8, line.find(',') - 8)) >= kept) // {"tick":T,...
            break;
        must += line.size() + 1;
    }
    std::printf("robot %d acknowledged %ld ticks; its log keeps %zu bytes, %zu required\n", victim, kept + 1,
                text.size(), must);
    EXPECT_GT(must, 0u) << "by tick 40 every robot has logged a head (a test with teeth)";
    EXPECT_GE(text.size(), must) << "lines of flushed ticks were lost";

    // launch/swarm.sh ran swarm-metrics: a result, naming the dead robot.
    const std::string result = read_file(dir + "/result.json");
    // (A slow tick on a loaded machine may make the world give up on another robot too.)
    const auto dead = summary_values(result, "dead");
    EXPECT_NE(std::find(dead.begin(), dead.end(), static_cast<double>(victim)), dead.end())
        << result << read_file(dir + "/world-summary.json") << read_file(dir + "/logs/world.log");
    EXPECT_FALSE(has(result, "\"incomplete\"")) << result;
}

TEST(Durable, ASwarmWorldWhoseTraceIsOnAFullDiskEndsTheRunWithAnErrorNamingTheFile)
{
    const auto runs = runs_root("full_disk_world");
    const auto dir = runs + "/run";
    std::filesystem::create_directories(dir);
    // /dev/full: every write fails with ENOSPC.
    std::filesystem::create_symlink("/dev/full", dir + "/trace.tsv");
    const auto run = run_swarm(runs, "run", small_swarm(2, 5.0, 1));
    EXPECT_NE(run.status, 0);
    const std::string world = read_file(dir + "/logs/world.log");
    EXPECT_TRUE(has(world, "swarm-world: cannot write trace file " + dir + "/trace.tsv: No space left on device"))
        << world;
    EXPECT_FALSE(std::filesystem::exists(dir + "/world-summary.json")) << "no summary of a normal end";
    EXPECT_FALSE(std::filesystem::exists(dir + "/result.json"));
}

TEST(Durable, NodesWhoseEventLogsAreOnAFullDiskExitWithAnErrorNamingTheirLog)
{
    const auto runs = runs_root("full_disk_nodes");
    const auto dir = runs + "/run";
    std::filesystem::create_directories(dir + "/events");
    // A one-page tmpfs in the test's private mount namespace: full after the first 4 KiB.
    std::string script = "mount -t tmpfs -o size=4k tmpfs " + dir + "/events && " + SWARM_SOURCE_DIR +
                         "/launch/swarm.sh --runs " + runs + " --name run";
    for (const auto& s : small_swarm(2, 20.0, 1))
        script += " --set " + s;
    script += "; true";
    (void)run_script_in_netns(script);
    // The first node to fill the page fails on its event log; one whose log fit may fail on
    // its traffic figures instead. Either way: an error naming the file, no silent end.
    int event_log_errors = 0;
    for (int k = 0; k < 2; ++k) {
        const std::string node = read_file(dir + "/logs/node-" + std::to_string(k) + ".log");
        EXPECT_TRUE(has(node, "swarm-node: cannot write ") && has(node, dir + "/events/node-" + std::to_string(k)) &&
                    has(node, ": No space left on device"))
            << node;
        event_log_errors += has(node, "swarm-node: cannot write event log " + dir + "/events/node-" +
                                          std::to_string(k) + ".jsonl: No space left on device");
    }
    EXPECT_GE(event_log_errors, 1);
    const std::string world = read_file(dir + "/logs/world.log");
    EXPECT_TRUE(has(world, "declared dead")) << world;
}

} // namespace
} // namespace swarm::systest
