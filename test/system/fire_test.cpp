// The fire scenario end to end over the real processes and DDS (paper, Sections 4.1–4.2 and 5):
// A-GLBS, navigation, S-GLBS with the imposed delay or the local trigger, the world's fire model
// and the milestones.
// The in-process scenarios (imposed delays, the Δt sweep against real runs, failures as results)
// are unit tests: test/unit/run/fire_scenario_test.cpp.
#include "common/json.hpp"
#include "run_helpers.hpp"

#include <algorithm>
#include <gtest/gtest.h>

namespace swarm::systest {
namespace {

using swarm::JsonValue;

constexpr std::uint64_t seed = 2; // R_sync needs 1.2 s to hold the ready block with this seed: Δt = 0.1 s is too short

JsonValue result_of(const std::string& run_dir) { return swarm::parse_json(read_file(run_dir + "/result.json")); }

/// swarm-sim, run with `sets` (the DDS run's, without its domain) into RUNS/sim, writes every
/// robot's event log, the trace, the fire's log and the heads as the DDS run in `dds_dir` did.
void expect_swarm_sims_bytes(const std::string& runs, const std::string& dds_dir, const std::vector<std::string>& sets)
{
    ASSERT_EQ(run_sim(runs, "sim", sets), 0);
    for (int r = 0; r < 21; ++r) {
        const auto file = "/events/node-" + std::to_string(r) + ".jsonl";
        EXPECT_TRUE(read_file(dds_dir + file) == read_file(runs + "/sim" + file)) << "robot " << r << "'s log differs";
    }
    for (const char* file : {"/trace.tsv", "/fire.jsonl", "/heads.txt"})
        EXPECT_TRUE(read_file(dds_dir + file) == read_file(runs + "/sim" + file)) << file << " differs";
}

bool flag(const JsonValue& result, const char* section, const char* key)
{
    return result.find(section)->find(key)->boolean;
}

TEST(Fire, TheDefaultScenarioOverDdsPutsTheFireOutWithEveryMilestoneInOrder)
{
    const auto runs = runs_root("fire_default");
    const auto run = run_swarm(
        runs, "run",
        {"seed=" + std::to_string(seed), "clock.duration=120", "dds.domain=" + std::to_string(random_domain())});
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    ASSERT_EQ(read_lines(run.dir + "/heads.txt").size(), 21u) << "21 robots, one process each";
    const auto result = result_of(run.dir);
    EXPECT_EQ(result.find("failure")->kind, JsonValue::Kind::null);
    EXPECT_TRUE(flag(result, "success", "ground_truth"));
    EXPECT_TRUE(flag(result, "success", "criterion"));
    const auto* m = result.find("milestones");
    double last = 0.0;
    for (const auto* key : {"t_a1", "t_a2", "t_a3", "t_s1", "t_s2", "t_s3"}) {
        const auto* v = m->find(key);
        ASSERT_TRUE(v && v->kind != JsonValue::Kind::null) << key << " not reached";
        EXPECT_LE(last, v->number) << key << " out of order";
        last = v->number;
    }
    // glbs.ready_on: state: Δt from R_sync's last arrival, or a block period past the block
    // that brought the state if that is later (node/trigger/trigger.hpp).
    const double t_s1 = m->find("t_s1")->number, t_s2 = m->find("t_s2")->number;
    EXPECT_NEAR(m->find("trigger")->number, std::max(t_s1 + 10.0, t_s2 + 2.0), 0.11)
        << "trigger = max(t_s1 + Δt, t_s2 + period)";
    EXPECT_TRUE(read_file(run.dir + "/fire.jsonl").find("\"fire_out\":true") != std::string::npos);
}

TEST(Fire, OverDdsATooShortImposedDelayMissesTheSynchronousShot)
{
    const auto runs = runs_root("fire_dds_short");
    const auto run = run_swarm(runs, "run",
                               {"seed=" + std::to_string(seed), "clock.duration=75", "glbs.imposed_delay=0.1",
                                "dds.domain=" + std::to_string(random_domain())});
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    const auto result = result_of(run.dir);
    EXPECT_FALSE(flag(result, "success", "criterion"));
    EXPECT_FALSE(flag(result, "success", "ground_truth"));
    EXPECT_EQ(result.find("failure")->string, "s_glbs_missed");
    EXPECT_TRUE(read_file(run.dir + "/fire.jsonl").find("\"water_on\"") != std::string::npos) << "robots did shoot";
    EXPECT_TRUE(read_file(run.dir + "/fire.jsonl").find("fire_out") == std::string::npos) << "but not together";
}

TEST(Fire, OverDdsTheLocalTriggerPutsTheFireOutWithDriftedClocksAsSwarmSimDoes)
{
    // No shared clock and no Δt: the extinguishers agree on a countdown over swarm/chain (kind 7).
    const auto runs = runs_root("fire_dds_local");
    std::vector<std::string> sets{"seed=" + std::to_string(seed), "clock.duration=120",
                                  "glbs.trigger=local",           "clock.drift=true",
                                  "clock.max_offset=0.5",         "dds.domain=" + std::to_string(random_domain())};
    const auto run = run_swarm(runs, "dds", sets);
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    const auto result = result_of(run.dir);
    EXPECT_EQ(result.find("trigger")->string, "local");
    EXPECT_TRUE(flag(result, "success", "ground_truth"));
    EXPECT_TRUE(flag(result, "success", "criterion"));
    EXPECT_EQ(result.find("success")->find("shot_spread")->number, 0.0) << "every extinguisher in one tick";
    sets.pop_back();
    expect_swarm_sims_bytes(runs, run.dir, sets);
}

TEST(Fire, OverDdsASwarmThatChoosesItsOwnDelayShootsAtItAsSwarmSimDoes)
{
    // glbs.imposed_delay: auto: the arrivals' proposals cross the wire (TransactionMsg::delay_ms),
    // and every extinguisher shoots at the Δt its R_sync chose, as in one process.
    const auto runs = runs_root("fire_dds_auto");
    std::vector<std::string> sets{"seed=" + std::to_string(seed), "clock.duration=120", "glbs.imposed_delay=auto",
                                  "dds.domain=" + std::to_string(random_domain())};
    const auto run = run_swarm(runs, "dds", sets);
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    const auto result = result_of(run.dir);
    EXPECT_TRUE(result.find("auto_delay")->boolean);
    EXPECT_GT(result.find("imposed_delay")->number, 2.0) << "the swarm measured some lag";
    EXPECT_TRUE(flag(result, "success", "ground_truth"));
    sets.pop_back();
    expect_swarm_sims_bytes(runs, run.dir, sets);
}

} // namespace
} // namespace swarm::systest
