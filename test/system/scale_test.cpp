// Paper-size swarms (issue 11): robots packed several to a swarm-node process keep their own
// keys, chain, controller and endpoints, and their traffic still crosses the DDS topics, so a
// packed run writes the bytes of a run with one process per robot (which swarm-sim's equal).
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <set>
#include <thread>

namespace swarm::systest {
namespace {

TEST(Scale, RobotsPackedSeveralToAProcessWriteTheBytesOfOneProcessPerRobot)
{
    const auto runs = runs_root("scale_packed");
    const std::vector<std::string> sets{"swarm.robots=8", "arena.area=2", "clock.duration=30", "seed=3",
                                        "dds.domain=" + std::to_string(random_domain())};
    // 3 + 3 + 2: containers of unequal size.
    const auto packed = run_swarm(runs, "packed", sets, {"--pack", "3"});
    ASSERT_EQ(packed.status, 0) << read_file(packed.dir + "/logs/world.log");
    const auto pids = read_pids(packed.dir);
    EXPECT_EQ(pids.at("node-0"), pids.at("node-2"));
    EXPECT_NE(pids.at("node-2"), pids.at("node-3"));
    EXPECT_EQ(pids.at("node-6"), pids.at("node-7"));
    ASSERT_EQ(run_sim(runs, "sim", {sets.begin(), sets.end() - 1}), 0);
    std::size_t lines = 0;
    for (int r = 0; r < 8; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(packed.dir + file) == read_file(runs + "/sim" + file))
            << "robot " << r << "'s log differs";
        lines += read_lines(packed.dir + file).size();
    }
    EXPECT_GT(lines, 100u) << "the logs hold real traffic";
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt"})
        EXPECT_TRUE(read_file(packed.dir + file) == read_file(runs + "/sim" + file)) << file << " differs";
}

TEST(Scale, FortyProcessesFindEachOtherThroughTheDiscoveryServerAndWriteSwarmSimsBytes)
{
    // dds.discovery: server (issue 25): every node announces itself to the world's participant
    // only, so nothing but the server could have told the nodes of each other.
    const auto runs = runs_root("scale_discovery_server");
    const std::vector<std::string> sets{"swarm.robots=40",      "arena.area=13.4",
                                        "clock.duration=10",    "seed=5",
                                        "dds.discovery=server", "dds.domain=" + std::to_string(random_domain())};
    const auto run = run_swarm(runs, "server", sets, {"--pack", "1"});
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    // What Fast DDS made of each participant, as each process logs it.
    EXPECT_NE(read_file(run.dir + "/logs/world.log").find("swarm-world: discovery: SERVER"), std::string::npos);
    for (const int r : {0, 39})
        EXPECT_NE(
            read_file(run.dir + "/logs/node-" + std::to_string(r) + ".log").find(": discovery: CLIENT of 127.0.0.1:"),
            std::string::npos)
            << "robot " << r;
    const auto pids = read_pids(run.dir);
    std::set<pid_t> processes;
    for (const auto& [name, pid] : pids)
        processes.insert(pid);
    EXPECT_EQ(processes.size(), 41u) << "the world and one process per robot";
    ASSERT_EQ(run_sim(runs, "sim", {sets.begin(), sets.end() - 1}), 0);
    for (int r = 0; r < 40; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(run.dir + file) == read_file(runs + "/sim" + file)) << "robot " << r << "'s log differs";
    }
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt"})
        EXPECT_TRUE(read_file(run.dir + file) == read_file(runs + "/sim" + file)) << file << " differs";
}

/// Runs `sets` over DDS with `extra` launcher options and in swarm-sim: every file both write
/// must be the same bytes.
void expect_swarm_sims_bytes(const std::string& runs, const std::vector<std::string>& sets, int robots,
                             const std::vector<std::string>& extra)
{
    const auto run = run_swarm(runs, "dds", sets, extra);
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    std::vector<std::string> sim_sets;
    for (const auto& s : sets)
        if (s.rfind("dds.", 0) != 0)
            sim_sets.push_back(s);
    ASSERT_EQ(run_sim(runs, "sim", sim_sets), 0);
    for (int r = 0; r < robots; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(run.dir + file) == read_file(runs + "/sim" + file)) << "robot " << r << "'s log differs";
    }
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt"})
        EXPECT_TRUE(read_file(run.dir + file) == read_file(runs + "/sim" + file)) << file << " differs";
}

TEST(Scale, FortyProcessesWhoseChainTheWorldRelaysWriteSwarmSimsBytesPackedOrNot)
{
    // dds.chain: world (issue 25): no swarm/chain endpoints, so discovery is 2N endpoints.
    for (const char* pack : {"1", "7"}) {
        const auto runs = runs_root(std::string("scale_chain_via_world_pack") + pack);
        const std::vector<std::string> sets{"swarm.robots=40",
                                            "arena.area=13.4",
                                            "clock.duration=10",
                                            "seed=6",
                                            "dds.chain=world",
                                            "dds.discovery=server",
                                            "dds.domain=" + std::to_string(random_domain())};
        expect_swarm_sims_bytes(runs, sets, 40, {"--pack", pack});
    }
}

TEST(Scale, TheLauncherPacksRobotsIntoTwoProcessesPerCoreBeyondSixteenRobotsPerCore)
{
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    const int robots = 16 * cores + 1;
    const auto runs = runs_root("scale_auto_pack");
    const auto run =
        run_swarm(runs, "run",
                  {"swarm.robots=" + std::to_string(robots), "arena.area=" + std::to_string(robots / 3 + 1),
                   "clock.duration=3", "dds.domain=" + std::to_string(random_domain())});
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    std::set<pid_t> processes;
    for (const auto& [name, pid] : read_pids(run.dir))
        if (name != "world")
            processes.insert(pid);
    EXPECT_EQ(processes.size(), static_cast<std::size_t>(2 * cores));
    EXPECT_EQ(read_lines(run.dir + "/heads.txt").size(), static_cast<std::size_t>(robots)) << "every robot finished";
}

TEST(Scale, UpToSixteenRobotsPerCoreEachRobotIsAProcessOfItsOwn)
{
    const auto runs = runs_root("scale_no_pack");
    const auto run = run_swarm(
        runs, "run",
        {"swarm.robots=4", "arena.area=2", "clock.duration=2", "dds.domain=" + std::to_string(random_domain())});
    ASSERT_EQ(run.status, 0);
    std::set<pid_t> processes;
    for (const auto& [name, pid] : read_pids(run.dir))
        processes.insert(pid);
    EXPECT_EQ(processes.size(), 5u) << "the world and four nodes";
}

} // namespace
} // namespace swarm::systest
