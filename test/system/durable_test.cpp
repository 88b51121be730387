// Logs that survive a crash and runs that are complete or refused (issue 10), with the real
// processes: a node killed with SIGKILL at a random tick, a world and nodes on a full disk.
#include "run/metrics/run_logs.hpp"
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdio>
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
    const unsigned seed = std::random_device{}();
    std::printf("kill -9 seed %u\n", seed); // rerun a failure with this seed in the code
    std::mt19937 rng(seed);
    const int robots = 4;
    const int victim = std::uniform_int_distribution<int>(0, robots - 1)(rng);
    const int at_tick = std::uniform_int_distribution<int>(2, 120)(rng);
    std::printf("killing robot %d at tick %d\n", victim, at_tick);

    const auto runs = runs_root("kill_nine");
    const auto pid = start_swarm(runs, "run", small_swarm(robots, 15.0, 3));
    const auto dir = runs + "/run";
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + static_cast<std::size_t>(robots * at_tick), 60.0));
    const auto pids = read_pids(dir);
    const std::string node = "node-" + std::to_string(victim);
    ASSERT_EQ(pids.count(node), 1u);
    ASSERT_EQ(kill(pids.at(node), SIGKILL), 0);
    const auto run = wait_swarm(pid, runs, "run");
    EXPECT_EQ(run.status, 0) << read_file(dir + "/logs/world.log");

    // Every line the node wrote is whole, up to about the tick it died in.
    const std::string log = dir + "/events/" + node + ".jsonl";
    const std::string text = read_file(log);
    EXPECT_EQ(metrics::torn_line(text), 0u) << "lines are written whole, one write per tick";
    const auto record = metrics::parse_robot_events(text, victim, log, true);
    EXPECT_FALSE(record.final.has_value());
    EXPECT_FALSE(text.empty()) << "flushed every tick: not lost in a buffer";
    const auto lines = read_lines(log);
    ASSERT_FALSE(lines.empty());
    const std::string last_tick = lines.back().substr(8, lines.back().find(',') - 8); // {"tick":T,...
    EXPECT_GE(std::stoi(last_tick) + 20, at_tick) << "the log reaches (nearly) the tick of the kill: " << lines.back();

    // launch/swarm.sh ran swarm-metrics: a result, naming the dead robot.
    const std::string result = read_file(dir + "/result.json");
    EXPECT_TRUE(has(result, "\"dead\":[" + std::to_string(victim) + "]")) << result;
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
    for (int k = 0; k < 2; ++k) {
        const std::string node = read_file(dir + "/logs/node-" + std::to_string(k) + ".log");
        EXPECT_TRUE(has(node, "swarm-node: cannot write event log " + dir + "/events/node-" + std::to_string(k) +
                                  ".jsonl: No space left on device"))
            << node;
    }
    const std::string world = read_file(dir + "/logs/world.log");
    EXPECT_TRUE(has(world, "declared dead")) << world;
}

} // namespace
} // namespace swarm::systest
