// A chain that survives a restart (issue 10), with the real processes: a node killed with SIGKILL
// mid-run and started again with launch/swarm.sh's command line reloads its chain from its block
// store and rejoins; one started again after the world declared its robot dead refuses to run
// and leaves its files as they were.
#include "common/json.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain_files/block_store.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "run/identity.hpp"
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <signal.h>
#include <thread>

namespace swarm::systest {
namespace {

std::vector<std::string> four_robots(double duration, double dead_robot_timeout)
{
    return {"swarm.robots=4",
            "arena.area=2",
            "seed=3",
            "clock.duration=" + std::to_string(duration),
            "clock.dead_robot_timeout=" + std::to_string(dead_robot_timeout),
            "dds.domain=" + std::to_string(random_domain())};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The process is gone (a zombie holds no file, lock or port): kill -9 has taken effect.
void wait_until_dead(pid_t pid)
{
    for (int i = 0; i < 100; ++i) {
        const std::string status = read_file("/proc/" + std::to_string(pid) + "/status");
        if (status.empty() || has(status, "State:\tZ"))
            return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "process " << pid << " outlived kill -9 by 2 s";
}

/// launch/swarm.sh's command line for robot `id`, started again inside the swarm's namespaces.
pid_t restart_node(pid_t swarm, const std::string& dir, int id, const std::string& output)
{
    return start_in_namespaces_of(swarm,
                                  {std::string(SWARM_BUILD_DIR) + "/run/swarm-node", "--id", std::to_string(id),
                                   "--config", dir + "/config.yaml", "--run-dir", dir},
                                  output);
}

/// Waits for a restarted node; kills it by its pid if it outlives `timeout_s`.
int finish_node(pid_t pid, double timeout_s)
{
    const int status = wait_for_exit(pid, timeout_s);
    if (status < 0) {
        kill(pid, SIGKILL);
        (void)wait_for_exit(pid, 5.0);
    }
    return status;
}

/// How many blocks a block store holds (its records up to a torn tail).
std::size_t stored_blocks(const std::string& bytes, const std::string& dir)
{
    const auto genesis = chain_files::read_genesis_file(dir + "/genesis.yaml");
    const chain_files::StoreOwner owner{chain::genesis_hash(genesis), run::read_run_id(run::RunDir(dir))};
    return chain_files::parse_block_store(bytes, owner, "store").blocks.size();
}

TEST(Restart, ANodeKilledMidRunReloadsItsChainFromItsStoreRejoinsAndEndsOnTheSwarmsChain)
{
    const int victim = 1;
    const auto runs = runs_root("restart");
    const auto dir = runs + "/run";
    // Sealing stops at 60 s of sim time and the run goes on to 120 s, so that the swarm settles on
    // one head. Every robot is linked to every other throughout: the tick the restart lands on
    // depends on the wall clock, and with the robots' own links, in one run of five here, a robot
    // other than the restarted one ended on another head of the same height.
    // The world waits 10 s (the default) for the robot's acknowledgement: the restart must come
    // within that.
    auto sets = four_robots(120.0, 10.0);
    sets.push_back("chain.seal_until=60");
    const std::string links = runs + "/all.links";
    std::ofstream(links) << "0-: all\n";
    const pid_t swarm = start_swarm(runs, "run", sets, {"--links", links});
    // Tick 300 (30 s): about 15 blocks sealed.
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + 4 * 300, 120.0));
    const auto pids = read_pids(dir);
    const std::string node = "node-" + std::to_string(victim);
    ASSERT_EQ(pids.count(node), 1u);
    ASSERT_EQ(kill(pids.at(node), SIGKILL), 0);
    wait_until_dead(pids.at(node));
    const std::string log = dir + "/events/" + node + ".jsonl";
    const std::string store = dir + "/chain/" + node + ".blocks";
    const std::string log_before = read_file(log);
    const std::string store_before = read_file(store);
    const std::size_t blocks_before = stored_blocks(store_before, dir);
    ASSERT_GT(blocks_before, 0u) << "by tick 300 the robot holds blocks";

    const std::string output = runs + "/restarted-node.log";
    const pid_t restarted = restart_node(swarm, dir, victim, output);
    const auto run = wait_swarm(swarm, runs, "run");
    const int status = finish_node(restarted, 60.0);
    const std::string said = read_file(output);
    EXPECT_EQ(status, 0) << said;
    std::printf("swarm.sh exited %d; the restarted node %d\n%s", run.status, status, said.c_str());

    // It reloaded what its store held, and said so on stderr and in its log.
    const std::string reloaded = "reloaded " + std::to_string(blocks_before) + " blocks from " + store;
    EXPECT_TRUE(has(said, "swarm-node 1: restarting: " + reloaded)) << said;
    EXPECT_TRUE(has(said, "swarm-node 1: rejoined at tick ")) << said;
    const std::string log_after = read_file(log);
    EXPECT_EQ(log_after.substr(0, log_before.size()), log_before) << "the log was not appended to";
    EXPECT_TRUE(has(log_after.substr(log_before.size()),
                    "\"restart\":{\"reloaded_blocks\":" + std::to_string(blocks_before) + ","))
        << log_after.substr(log_before.size(), 400);
    const std::string store_after = read_file(store);
    EXPECT_EQ(store_after.substr(0, store_before.size()), store_before) << "the store was not appended to";
    EXPECT_GE(stored_blocks(store_after, dir), blocks_before);

    // The world took it back: a restart, not a death, in the summary; every tick acknowledged.
    const auto summary = parse_json(read_file(dir + "/world-summary.json"));
    ASSERT_EQ(summary.kind, JsonValue::Kind::object) << read_file(dir + "/logs/world.log");
    const JsonValue* restarts = summary.find("restarts");
    ASSERT_TRUE(restarts && restarts->array.size() == 1) << read_file(dir + "/world-summary.json");
    EXPECT_EQ(restarts->array[0].find("robot")->integer, victim);
    EXPECT_GE(restarts->array[0].find("tick")->integer, 300) << "killed once the trace held tick 299";
    EXPECT_TRUE(summary.find("dead")->array.empty()) << read_file(dir + "/world-summary.json");
    EXPECT_FALSE(summary.find("interrupted")->boolean);
    EXPECT_EQ(summary.find("ticks")->integer, 1200);
    EXPECT_TRUE(has(read_file(dir + "/logs/world.log"), "swarm-world: robot 1 restarted at tick "));

    // The metrics, once the restarted node has written its final line (swarm.sh ran them when its
    // own nodes had exited, maybe before this one): every robot on one head, and a result.
    const std::string metrics = std::string(SWARM_BUILD_DIR) + "/run/swarm-metrics";
    ASSERT_EQ(std::system((metrics + " --heads " + dir + " >/dev/null 2>&1").c_str()), 0);
    const auto heads = read_lines(dir + "/heads.txt");
    ASSERT_EQ(heads.size(), 4u);
    std::set<std::string> distinct;
    for (const auto& line : heads)
        distinct.insert(line.substr(line.find(':') + 1));
    EXPECT_EQ(distinct.size(), 1u) << read_file(dir + "/heads.txt");
    std::filesystem::remove(dir + "/result.json");
    EXPECT_EQ(std::system((metrics + " " + dir + " --quiet").c_str()), 0);
    EXPECT_TRUE(std::filesystem::exists(dir + "/result.json"));
}

TEST(Restart, ANodeStartedAgainAfterItsRobotWasDeclaredDeadRefusesAndLeavesItsFilesUntouched)
{
    const int victim = 2;
    const auto runs = runs_root("restart_dead");
    const auto dir = runs + "/run";
    // 10000 s of sim time: the run goes on long after the death (tens of wall seconds at a few
    // thousand ticks a wall second), for the restarted node to find the world; it is stopped
    // with Ctrl-C once the node has given up.
    // A dead-robot timeout with room: a neighbour of the victim first waits half of it for the
    // victim's last messages (the lockstep barrier), and under load at 1.5 s it was once late
    // enough to be declared dead too (CI, 2026-12-15).
    const pid_t swarm = start_swarm(runs, "run", four_robots(10000.0, 3.0));
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + 4 * 100, 120.0));
    const auto pids = read_pids(dir);
    const std::string node = "node-" + std::to_string(victim);
    ASSERT_EQ(kill(pids.at(node), SIGKILL), 0);
    wait_until_dead(pids.at(node));
    ASSERT_TRUE(wait_for_text(dir + "/logs/world.log", "robot 2 declared dead", 30.0))
        << read_file(dir + "/logs/world.log");
    const std::string log = dir + "/events/" + node + ".jsonl";
    const std::string store = dir + "/chain/" + node + ".blocks";
    const std::string log_before = read_file(log);
    const std::string store_before = read_file(store);
    ASSERT_FALSE(log_before.empty());

    const std::string output = runs + "/restarted-node.log";
    const pid_t restarted = restart_node(swarm, dir, victim, output);
    const int status = finish_node(restarted, 60.0);
    const std::string said = read_file(output);
    EXPECT_EQ(status, 5) << said;
    EXPECT_TRUE(has(said, "swarm-node 2: the world has declared robot 2 dead")) << said;
    EXPECT_TRUE(has(said, "a restarted node cannot rejoin, exiting with its event log and block store untouched"))
        << said;
    EXPECT_EQ(read_file(log), log_before) << "the log of a refused restart changed";
    EXPECT_EQ(read_file(store), store_before) << "the store of a refused restart changed";

    // The store of another run of the same config and seed (same genesis, other run id), as a
    // copy between run directories leaves it: refused before the node looks for the world.
    std::string foreign = store_before;
    const std::size_t run_id_at = chain_files::block_store_header_size - chain_files::block_store_run_id_size;
    foreign.replace(run_id_at, chain_files::block_store_run_id_size, "0123456789abcdef");
    write_file(store, foreign);
    const pid_t copied = restart_node(swarm, dir, victim, output);
    EXPECT_EQ(finish_node(copied, 60.0), 1);
    const std::string refused = read_file(output);
    EXPECT_TRUE(has(refused, "the store of another run (run id 0123456789abcdef, this run's is " +
                                 run::read_run_id(run::RunDir(dir)) + ")"))
        << refused;
    write_file(store, store_before);

    kill(-swarm, SIGINT); // Ctrl-C: the world writes its summary, marked interrupted
    (void)wait_swarm(swarm, runs, "run");
    const std::string summary = read_file(dir + "/world-summary.json");
    EXPECT_TRUE(has(summary, "\"dead\":[2]")) << summary;
    EXPECT_FALSE(has(summary, "restarts")) << summary;
    EXPECT_EQ(read_file(log), log_before);
    EXPECT_EQ(read_file(store), store_before);
}

} // namespace
} // namespace swarm::systest
