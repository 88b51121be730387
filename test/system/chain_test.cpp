// Robots keep one chain over DDS: the real processes, traffic only between linked robots.
#include "node/chain_files/block_store.hpp"
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

namespace swarm::systest {
namespace {

/// Shell that returns once the swarm started as $swarm has every node up and its world holds the
/// first tick for --start-when (its log says so), or once the swarm has ended.
std::string await_held_first_tick(const std::string& run_dir)
{
    return "grep -q -m1 'the first tick waits for' < <(tail -n +1 -F --pid=$swarm '" + run_dir +
           "/logs/world.log' 2>/dev/null); ";
}

std::vector<std::string> eight_robots(double duration, std::uint64_t seed)
{
    return {"swarm.robots=8", "arena.area=1", "clock.duration=" + std::to_string(duration),
            "seed=" + std::to_string(seed), "dds.domain=" + std::to_string(random_domain())};
}

std::vector<std::string> event_lines(const std::string& run_dir, int robot)
{
    return read_lines(run_dir + "/events/node-" + std::to_string(robot) + ".jsonl");
}

/// The number after "key": in a JSON line (flat enough for our logs).
long long field(const std::string& line, const std::string& key)
{
    const auto at = line.find("\"" + key + "\":");
    return at == std::string::npos ? -1 : std::stoll(line.substr(at + key.size() + 3));
}

std::set<std::string> distinct_heads(const std::string& run_dir)
{
    std::set<std::string> heads;
    for (const auto& line : read_lines(run_dir + "/heads.txt"))
        heads.insert(line.substr(line.find(':') + 1));
    return heads;
}

TEST(Chain, EightRobotsInASmallArenaKeepOneChainSealedBySeveralRobots)
{
    const auto runs = runs_root("chain_eight");
    auto sets = eight_robots(120.0, 3);
    sets.push_back("chain.seal_until=110"); // then 10 s to converge
    const auto run = run_swarm(runs, "run", sets);
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    const auto heads = distinct_heads(run.dir);
    ASSERT_EQ(read_lines(run.dir + "/heads.txt").size(), 8u);
    EXPECT_EQ(heads.size(), 1u) << read_file(run.dir + "/heads.txt");
    std::set<int> sealers;
    long long height = 0;
    for (int r = 0; r < 8; ++r)
        for (const auto& line : event_lines(run.dir, r)) {
            if (line.find("\"sealed\"") != std::string::npos)
                sealers.insert(r);
            height = std::max(height, field(line, "height"));
        }
    EXPECT_GE(sealers.size(), 4u) << "blocks come from several sealers";
    EXPECT_GE(height, 40) << "about one block per 2 s period over 120 s";
    EXPECT_TRUE(run.shm_left.find("fastrtps_") == std::string::npos);
}

TEST(Chain, AMinorityPartitionStallsAndIsReorganisedIntoTheMajorityChainOnMerge)
{
    // 8 sealers: a group of at most floor(8/2) = 4 may seal one block per member, then stalls.
    const auto runs = runs_root("chain_partition");
    const auto links = write_file(runs + "/links.txt", "0-299: all\n300-899: 0 1 2 | 3 4 5 6 7\n900-: all\n");
    auto sets = eight_robots(130.0, 5);
    sets.push_back("chain.seal_until=124"); // blocks take up to 0.75 s a hop (geth profile): 6 s to agree
    const auto run = run_swarm(runs, "run", sets, {"--links", links});
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");

    for (int r : {0, 1, 2}) {
        long long at_split = -1, last_in_partition = -1, changes_late = 0;
        bool reorg_after_merge = false;
        for (const auto& line : event_lines(run.dir, r)) {
            const auto tick = field(line, "tick");
            const auto h = field(line, "height");
            if (h < 0 || line.find("\"final\"") != std::string::npos)
                continue;
            if (tick < 300)
                at_split = h;
            else if (tick < 900) {
                last_in_partition = h;
                changes_late += tick >= 500;
            } else if (line.find("\"reorg\":true") != std::string::npos)
                reorg_after_merge = true;
        }
        ASSERT_GE(at_split, 0);
        if (last_in_partition >= 0) {
            EXPECT_LE(last_in_partition - at_split, 3) << "robot " << r << ": at most one block per member";
        }
        EXPECT_EQ(changes_late, 0) << "robot " << r << ": the minority stalls";
        EXPECT_TRUE(reorg_after_merge || last_in_partition < 0) << "robot " << r << " was not reorganised";
    }
    EXPECT_EQ(distinct_heads(run.dir).size(), 1u) << read_file(run.dir + "/heads.txt");
}

TEST(Chain, BadMessagesFromAHostileParticipantAreRejectedAndCountedAndNodesKeepRunning)
{
    const auto runs = runs_root("chain_hostile");
    const auto links = write_file(runs + "/links.txt", "0-: all\n");
    const int domain = random_domain();
    std::ostringstream script;
    // Inside one private namespace: the swarm, and the injector once the world holds its first tick. The
    // world holds its first tick until the injector's writer has matched every inbox, so that its
    // messages land mid-run however fast the run goes.
    script << "'" << SWARM_SOURCE_DIR << "/launch/swarm.sh' --runs '" << runs << "' --name run --links '" << links
           << "' --start-when '" << runs << "/matched' --set swarm.robots=4 --set arena.area=1 --set clock.duration=600"
           << " --set dds.domain=" << domain << " & swarm=$!; " << await_held_first_tick(runs + "/run") << "'"
           << SWARM_BUILD_DIR << "/test/system/swarm-inject' --run-dir '" << runs
           << "/run' --target 2 --at 150 --matched-file '" << runs << "/matched' > '" << runs
           << "/inject.log' 2>&1; wait $swarm";
    const auto status = run_script_in_netns(script.str());
    ASSERT_EQ(status, 0) << read_file(runs + "/run/logs/world.log");
    ASSERT_TRUE(read_file(runs + "/inject.log").find("sent 6 bad messages") != std::string::npos)
        << read_file(runs + "/inject.log");

    const auto log = read_file(runs + "/run/events/node-2.jsonl");
    for (const auto* expected :
         {"\"wire_dropped\":{\"reason\":\"unknown_kind\"", "\"wire_dropped\":{\"reason\":\"wrong_count\"",
          "\"reason\":\"unknown_sender\"", "\"reason\":\"not_linked\"", "\"detail\":\"unknown_sealer\"",
          "\"detail\":\"bad_signature\""})
        EXPECT_TRUE(log.find(expected) != std::string::npos) << "node 2's log lacks " << expected;
    EXPECT_EQ(read_lines(runs + "/run/heads.txt").size(), 4u);
    EXPECT_EQ(distinct_heads(runs + "/run").size(), 1u) << read_file(runs + "/run/heads.txt");
}

/// Runs the same 8-robot swarm over DDS and in swarm-sim; every log must match byte for byte.
/// `dds_dir` is set to the DDS run's directory.
void expect_sim_equals_dds(const std::string& name, std::vector<std::string> sets, std::string& dds_dir)
{
    const auto runs = runs_root(name);
    const auto dds = run_swarm(runs, "dds", sets);
    dds_dir = dds.dir;
    ASSERT_EQ(dds.status, 0) << read_file(dds.dir + "/logs/world.log");
    std::erase_if(sets, [](const std::string& s) { return s.rfind("dds.", 0) == 0; }); // in-process: no DDS
    ASSERT_EQ(run_sim(runs, "sim", sets), 0);
    const auto sim_dir = runs + "/sim";
    std::size_t lines = 0;
    for (int r = 0; r < 8; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(dds.dir + file) == read_file(sim_dir + file)) << "robot " << r << "'s event logs differ";
        lines += read_lines(dds.dir + file).size();
    }
    EXPECT_GT(lines, 400u) << "the logs hold real traffic";
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt"})
        EXPECT_TRUE(read_file(dds.dir + file) == read_file(sim_dir + file)) << file << " differs";
    // The same tick driver stores the blocks on both paths: the same records, after a header
    // that differs only in the run's id.
    for (int r = 0; r < 8; ++r) {
        const auto file = "/chain/node-" + std::to_string(r) + ".blocks";
        const auto dds_store = read_file(dds.dir + file), sim_store = read_file(sim_dir + file);
        ASSERT_GT(sim_store.size(), chain_files::block_store_header_size) << "robot " << r << " stored no block";
        EXPECT_TRUE(dds_store.substr(chain_files::block_store_header_size) ==
                    sim_store.substr(chain_files::block_store_header_size))
            << "robot " << r << "'s block stores differ";
    }
}

TEST(Chain, SwarmSimAndTheMultiProcessDdsRunWriteByteIdenticalLogs)
{
    std::string dds;
    expect_sim_equals_dds("chain_equivalence", eight_robots(60.0, 9), dds);
}

TEST(Chain, SwarmSimAndDdsStayByteIdenticalOverALossyQueuedDelayedNetwork)
{
    auto sets = eight_robots(60.0, 11);
    for (const char* s : {"comm.profile=radio", "comm.loss=0.2", "comm.latency=0.3", "comm.jitter=0.4",
                          "comm.bandwidth=4000", "comm.setup_delay=0.5"})
        sets.emplace_back(s);
    std::string dds;
    expect_sim_equals_dds("chain_equivalence_lossy", sets, dds);
    std::string logs;
    for (int r = 0; r < 8; ++r)
        logs += read_file(dds + "/events/node-" + std::to_string(r) + ".jsonl");
    EXPECT_TRUE(logs.find("\"lost\":") != std::string::npos) << "the network lost nothing: not the model asked for";
}

TEST(Chain, RelayedByTheWorldTheChainTrafficWritesSwarmSimsBytesWithNoChainTopic)
{
    // dds.chain: world: every chain message rides in its sender's actuation and its receiver's
    // next sensors, and no node creates a swarm/chain endpoint to wait for.
    auto sets = eight_robots(60.0, 13);
    for (const char* s : {"dds.chain=world", "comm.profile=radio", "comm.loss=0.1"})
        sets.emplace_back(s);
    std::string dds;
    expect_sim_equals_dds("chain_via_world", sets, dds);
    for (int r = 0; r < 8; ++r) {
        const auto log = read_file(dds + "/logs/node-" + std::to_string(r) + ".log");
        EXPECT_EQ(log.find("matched every robot's chain"), std::string::npos)
            << "robot " << r << " waited for swarm/chain endpoints";
        // Its sensors are its clock, and they also say when the run is over.
        EXPECT_NE(log.find("which its sensors carry"), std::string::npos) << "robot " << r << " read swarm/tick";
        EXPECT_EQ(log.find("lost the world"), std::string::npos) << "robot " << r << " missed the final tick";
    }
}

TEST(Chain, AMonitorAttachedToARunningSwarmSeesTheWorldAndTheChainTraffic)
{
    const auto runs = runs_root("monitor");
    const int domain = random_domain();
    std::ostringstream script;
    // The world holds its first tick until the monitor has found the run: 6 robots step thousands
    // of ticks a wall second, and a monitor may take longer than the whole run to discover it.
    script << "'" << SWARM_SOURCE_DIR << "/launch/swarm.sh' --runs '" << runs << "' --start-when '" << runs
           << "/matched' --name run --set swarm.robots=6 --set arena.area=1 --set clock.duration=600 --set dds.domain="
           << domain << " >/dev/null 2>&1 & swarm=$!; " << await_held_first_tick(runs + "/run") << "'"
           << SWARM_BUILD_DIR << "/run/swarm-monitor' --run-dir '" << runs << "/run' --matched-file '" << runs
           << "/matched' --seconds 60 > '" << runs << "/monitor.txt'; wait $swarm";
    const auto status = run_script_in_netns(script.str());
    ASSERT_EQ(status, 0);
    const auto lines = read_lines(runs + "/monitor.txt");
    ASSERT_GE(lines.size(), 10u) << read_file(runs + "/monitor.txt");
    EXPECT_EQ(lines.back().rfind("tick 6000 ", 0), 0u) << "it follows the run to its end: " << lines.back();
    EXPECT_TRUE(lines.back().find("status=") != std::string::npos) << lines.back();
    EXPECT_TRUE(lines.back().find("block=") != std::string::npos) << lines.back();
    EXPECT_EQ(read_lines(runs + "/run/heads.txt").size(), 6u) << "the swarm ran undisturbed";
}

TEST(Chain, ByzantineRobotsOverDdsAreRefusedOrSeenAsInSwarmSimByteForByte)
{
    // Two faulty minds in real processes (issue 13): a forger and an equivocator. The honest
    // nodes refuse the forged seals and see the equivocation, exactly as swarm-sim's do.
    auto sets = eight_robots(60.0, 9);
    sets.emplace_back("byzantine=[{robot: 0, kind: forged_seal}, {robot: 3, kind: equivocate}]");
    std::string dds;
    expect_sim_equals_dds("chain_byzantine", sets, dds);
    std::string honest;
    for (int r : {1, 2, 4, 5, 6, 7})
        honest += read_file(dds + "/events/node-" + std::to_string(r) + ".jsonl");
    EXPECT_NE(honest.find(R"("reason":"invalid_block","detail":"bad_seal")"), std::string::npos);
    EXPECT_NE(honest.find(R"("equivocation":[{"sealer":")"), std::string::npos);
    EXPECT_NE(read_file(dds + "/events/node-0.jsonl").find(R"("byzantine":{"forged":)"), std::string::npos);
}

} // namespace
} // namespace swarm::systest
