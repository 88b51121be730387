// Run identity (issue 10): two swarms on one host, started together in one network namespace and
// one /dev/shm, each write exactly the bytes they write alone (swarm-sim's, which a lone DDS run
// matches byte for byte: chain_test.cpp). Before run ids they merged: each world counted the
// other's acknowledgements and the chains mixed.
#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

namespace swarm::systest {
namespace {

/// A small swarm that reaches every GLBS milestone in 30 s (so that a wrong t_a2 or t_s3 shows).
std::vector<std::string> swarm_of(int robots, std::uint64_t seed)
{
    return {"swarm.robots=" + std::to_string(robots),
            "arena.area=1",
            "clock.duration=30",
            "seed=" + std::to_string(seed),
            "glbs.r_est=2",
            "glbs.delta_r_sync=1",
            "glbs.delta_r_async=0",
            "glbs.imposed_delay=2"};
}

std::string launch(const std::string& runs, const std::string& name, const std::vector<std::string>& sets)
{
    std::ostringstream line;
    line << "'" << SWARM_SOURCE_DIR << "/launch/swarm.sh' --runs '" << runs << "' --name " << name;
    for (const auto& s : sets)
        line << " --set " << s;
    line << " >'" << runs << "/" << name << ".out' 2>&1";
    return line.str();
}

/// Starts both launches at once in one namespace; true when both exit 0.
bool run_together(const std::string& runs, const std::vector<std::string>& a, const std::vector<std::string>& b)
{
    const std::string script =
        launch(runs, "a", a) + " & first=$!; " + launch(runs, "b", b) + "; second=$?; wait $first && [ $second -eq 0 ]";
    return run_script_in_netns(script) == 0;
}

/// The run in RUNS/NAME is the run swarm-sim makes of `sets` alone, file by file.
void expect_as_alone(const std::string& runs, const std::string& name, int robots, std::vector<std::string> sets)
{
    std::erase_if(sets, [](const std::string& s) { return s.rfind("dds.", 0) == 0; }); // in-process: no DDS
    ASSERT_EQ(run_sim(runs, name + "-alone", sets), 0);
    const std::string together = runs + "/" + name, alone = runs + "/" + name + "-alone";
    const std::string metrics = std::string(SWARM_BUILD_DIR) + "/run/swarm-metrics '" + alone + "' >/dev/null";
    ASSERT_EQ(std::system(metrics.c_str()), 0);
    std::size_t lines = 0;
    for (int r = 0; r < robots; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(together + file) == read_file(alone + file))
            << name << ": robot " << r << "'s log differs";
        lines += read_lines(together + file).size();
    }
    EXPECT_GT(lines, 50u) << name << ": the logs hold real traffic";
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt", "/result.json"})
        EXPECT_TRUE(read_file(together + file) == read_file(alone + file)) << name << ": " << file << " differs";
    EXPECT_NE(read_file(together + "/result.json").find("\"t_s3\":"), std::string::npos)
        << name << ": the switch did not complete: " << read_file(together + "/result.json");
}

TEST(Isolation, TwoDefaultSwarmsOfDifferentSizesAtOnceWriteTheBytesEachWritesAlone)
{
    const auto runs = runs_root("isolation_default");
    const auto a = swarm_of(4, 5), b = swarm_of(6, 7); // dds.domain: the default, auto
    ASSERT_TRUE(run_together(runs, a, b)) << read_file(runs + "/a.out") << read_file(runs + "/b.out");
    expect_as_alone(runs, "a", 4, a);
    expect_as_alone(runs, "b", 6, b);
}

TEST(Isolation, TwoLaunchesOfOneConfigOnOneDomainAreKeptApartByTheirRunIds)
{
    // Same config, seed and domain: the same topics and the same participant ids (ports); only
    // the run id, in every partition, tells the two swarms apart.
    const auto runs = runs_root("isolation_shared_domain");
    auto sets = swarm_of(4, 5);
    sets.push_back("dds.domain=" + std::to_string(random_domain()));
    ASSERT_TRUE(run_together(runs, sets, sets)) << read_file(runs + "/a.out") << read_file(runs + "/b.out");
    const auto id_a = read_file(runs + "/a/run-id"), id_b = read_file(runs + "/b/run-id");
    EXPECT_EQ(id_a.size(), 17u) << id_a;
    EXPECT_NE(id_a, id_b) << "two launches of one config and seed share a run id";
    expect_as_alone(runs, "a", 4, sets);
    expect_as_alone(runs, "b", 4, sets);
}

} // namespace
} // namespace swarm::systest
