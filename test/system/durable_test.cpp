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

/// A bash script that does what launch/swarm.sh does for a run in `dir` (which must not exist),
/// with `prepare` run between the preparation and the start, to plant a fault in the directory
/// (swarm.sh itself claims only a new directory).
std::string launch_by_hand(const std::string& dir, int robots, const std::vector<std::string>& sets,
                           const std::string& prepare)
{
    const std::string bin = std::string(SWARM_BUILD_DIR) + "/run/";
    std::string script = "mkdir -p '" + dir + "/logs' && '" + bin + "swarm-world'";
    for (const auto& s : sets)
        script += " --set " + s;
    script += " --write-config '" + dir + "/config.yaml' && '" + bin + "swarm-keygen' --config '" + dir +
              "/config.yaml' --out '" + dir + "' >/dev/null && " + prepare + " && { pids=; for k in $(seq 0 " +
              std::to_string(robots - 1) + "); do '" + bin + "swarm-node' --id $k --run-dir '" + dir + "' >'" + dir +
              "/logs/node-'$k'.log' 2>&1 & pids=\"$pids $!\"; done; '" + bin + "swarm-world' --run-dir '" + dir +
              "' >'" + dir + "/logs/world.log' 2>&1; status=$?; sleep 2; kill $pids 2>/dev/null; wait; exit $status; }";
    return script;
}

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
    // 300 s of sim time: an unloaded machine runs 4 robots at well under 1 ms a tick, so the run
    // must outlast the kill (a tick from 40 to 130, noticed by polling the trace) by thousands.
    const double duration = 300.0;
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
    // /dev/full: every write fails with ENOSPC.
    const int status =
        run_script_in_netns(launch_by_hand(dir, 2, small_swarm(2, 5.0, 1), "ln -s /dev/full '" + dir + "/trace.tsv'"));
    EXPECT_NE(status, 0);
    const std::string world = read_file(dir + "/logs/world.log");
    EXPECT_TRUE(has(world, "swarm-world: cannot write trace file " + dir + "/trace.tsv: No space left on device"))
        << world;
    EXPECT_FALSE(std::filesystem::exists(dir + "/world-summary.json")) << "no summary of a normal end";
    EXPECT_FALSE(std::filesystem::exists(dir + "/result.json"));
}

TEST(Durable, ASwarmWhoseDevShmIsFullRunsOverUdpSaysSoAndWritesTheBytesOfAnyRun)
{
    // Before: every process died of SIGBUS, silently. A 1 MiB /dev/shm holds one participant's
    // segment, not the run's three.
    const auto runs = runs_root("full_shm");
    const auto sets = small_swarm(2, 20.0, 4);
    ::setenv("SWARM_SHM_SIZE", "1M", 1);
    const auto run = run_swarm(runs, "run", sets);
    ::unsetenv("SWARM_SHM_SIZE");
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    EXPECT_TRUE(has(read_file(run.dir + "/logs/world.log"), "swarm-world: /dev/shm has 1024 KiB free"))
        << read_file(run.dir + "/logs/world.log");
    for (int k = 0; k < 2; ++k)
        EXPECT_TRUE(has(read_file(run.dir + "/logs/node-" + std::to_string(k) + ".log"), "uses UDP on 127.0.0.1 only"));
    ASSERT_EQ(run_sim(runs, "sim", sets), 0);
    for (const char* file : {"/events/node-0.jsonl", "/events/node-1.jsonl", "/trace.tsv", "/heads.txt"})
        EXPECT_TRUE(read_file(run.dir + file) == read_file(runs + "/sim" + file)) << file << " differs";
    EXPECT_FALSE(read_file(run.dir + "/events/node-0.jsonl").empty());
}

TEST(Durable, NodesWhoseEventLogsAreOnAFullDiskExitWithAnErrorNamingTheirLog)
{
    const auto runs = runs_root("full_disk_nodes");
    const auto dir = runs + "/run";
    // A one-page tmpfs in the test's private mount namespace: full after the first 4 KiB.
    (void)run_script_in_netns(
        launch_by_hand(dir, 2, small_swarm(2, 20.0, 1),
                       "mkdir '" + dir + "/events' && mount -t tmpfs -o size=4k tmpfs '" + dir + "/events'"));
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
