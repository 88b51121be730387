// The fire scenario end to end (paper, Sections 4.1–4.2 and 5): A-GLBS, navigation, S-GLBS with
// the imposed delay, the world's fire model and the milestones, over the real processes; and the
// Δt sweep of one run held against real runs (in-process, which the chain tests hold
// byte-identical to the DDS run).
#include "run_helpers.hpp"
#include "common/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace swarm::systest {
namespace {

using swarm::JsonValue;

constexpr std::uint64_t seed = 2; // R_sync needs 1.2 s to hold the ready block with this seed: Δt = 0.1 s is too short

JsonValue result_of(const std::string& run_dir) { return swarm::parse_json(read_file(run_dir + "/result.json")); }

double number(const JsonValue& v)
{
    return v.kind == JsonValue::Kind::integer ? static_cast<double>(v.integer) : v.number;
}

bool flag(const JsonValue& result, const char* section, const char* key)
{
    return result.find(section)->find(key)->boolean;
}

int metrics_for(const std::string& run_dir, const std::vector<std::string>& extra = {})
{
    std::vector<std::string> args = {std::string(SWARM_BUILD_DIR) + "/run/swarm-metrics", run_dir, "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return wait_command(start_command(args));
}

TEST(Fire, TheDefaultScenarioOverDdsPutsTheFireOutWithEveryMilestoneInOrder)
{
    const auto runs = runs_root("fire_default");
    const auto run = run_swarm(runs, "run",
                               {"seed=" + std::to_string(seed), "clock.duration=120",
                                "dds.domain=" + std::to_string(random_domain())});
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
        EXPECT_LE(last, number(*v)) << key << " out of order";
        last = number(*v);
    }
    EXPECT_NEAR(number(*m->find("trigger")) - number(*m->find("t_s2")), 10.0, 0.11) << "trigger = ready block + Δt";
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

std::vector<std::string> sim_sets(double delay)
{
    std::ostringstream d;
    d << delay;
    return {"seed=" + std::to_string(seed), "clock.duration=120", "glbs.imposed_delay=" + d.str()};
}

TEST(Fire, ATooShortImposedDelayFailsAndALargeOneSucceedsByCriterionAndByGroundTruth)
{
    const auto runs = runs_root("fire_delays");
    ASSERT_EQ(run_sim(runs, "short", sim_sets(0.1)), 0);
    ASSERT_EQ(run_sim(runs, "long", sim_sets(20.0)), 0);
    ASSERT_EQ(metrics_for(runs + "/short"), 0);
    ASSERT_EQ(metrics_for(runs + "/long"), 0);
    const auto short_run = result_of(runs + "/short");
    const auto long_run = result_of(runs + "/long");
    EXPECT_FALSE(flag(short_run, "success", "criterion"));
    EXPECT_FALSE(flag(short_run, "success", "ground_truth"));
    EXPECT_EQ(short_run.find("failure")->string, "s_glbs_missed");
    EXPECT_TRUE(read_file(runs + "/short/fire.jsonl").find("fire_out") == std::string::npos) << "the fire still burns";
    EXPECT_TRUE(flag(long_run, "success", "criterion"));
    EXPECT_TRUE(flag(long_run, "success", "ground_truth"));
}

TEST(Fire, EveryDelayFromOneRunAgreesWithRealRunsAtThatDelay)
{
    const auto runs = runs_root("fire_sweep");
    ASSERT_EQ(run_sim(runs, "one", sim_sets(10.0)), 0);
    ASSERT_EQ(metrics_for(runs + "/one", {"--delays", "0.1:3.0:0.1"}), 0);
    const auto sweep = result_of(runs + "/one");
    for (double delay : {0.1, 0.5, 1.0, 1.4, 1.5, 2.0, 3.0}) {
        const auto name = "d" + std::to_string(static_cast<int>(std::lround(delay * 10)));
        ASSERT_EQ(run_sim(runs, name, sim_sets(delay)), 0);
        ASSERT_EQ(metrics_for(runs + "/" + name), 0);
        const auto real = result_of(runs + "/" + name);
        const JsonValue* predicted = nullptr;
        for (const auto& row : sweep.find("by_delay")->array)
            if (std::abs(number(*row.find("delay")) - delay) < 1e-9)
                predicted = &row;
        ASSERT_NE(predicted, nullptr) << delay;
        EXPECT_EQ(predicted->find("criterion")->boolean, flag(real, "success", "criterion")) << "Δt " << delay;
        EXPECT_EQ(predicted->find("ground_truth")->boolean, flag(real, "success", "ground_truth")) << "Δt " << delay;
        EXPECT_NEAR(number(*predicted->find("s_glbs_time")), number(*real.find("s_glbs_time")), 1e-6) << delay;
    }
}

TEST(Fire, FailuresAreResultsNotCrashes)
{
    const auto runs = runs_root("fire_failures");
    // Too few robots for R_async (7): the swarm runs, the result says why nothing switched.
    ASSERT_EQ(run_sim(runs, "few", {"swarm.robots=5", "clock.duration=60"}), 0);
    ASSERT_EQ(metrics_for(runs + "/few"), 0);
    EXPECT_EQ(result_of(runs + "/few").find("failure")->string, "too_few_robots");
    // A run too short to find the fire.
    ASSERT_EQ(run_sim(runs, "short", {"seed=" + std::to_string(seed), "clock.duration=0.2"}), 0);
    ASSERT_EQ(metrics_for(runs + "/short"), 0);
    const auto shortened = result_of(runs + "/short");
    EXPECT_EQ(shortened.find("failure")->string, "fire_not_found");
    EXPECT_EQ(shortened.find("milestones")->find("t_a1")->kind, JsonValue::Kind::null);
}

} // namespace
} // namespace swarm::systest
