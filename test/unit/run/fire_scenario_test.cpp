// The fire scenario through whole in-process runs (paper, Sections 4.1–4.2 and 5): run_sim, then
// swarm-metrics' steps, both in this process. These were system tests that ran swarm-sim and
// swarm-metrics as subprocesses; no process boundary is under test here (the DDS runs stay in
// test/system/fire_test.cpp, and the chain system test holds swarm-sim byte-identical to them).
#include "run/sim/sim_run.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace swarm::run::test {
namespace {

constexpr std::uint64_t seed = 2; // R_sync needs 1.2 s to hold the ready block with this seed: Δt = 0.1 s is too short

bool flag(const JsonValue& result, const char* section, const char* key)
{
    return at(at(result, section), key).boolean;
}

ScenarioConfig sim_config(double delay)
{
    std::ostringstream d;
    d << delay;
    return scenario({"seed=" + std::to_string(seed), "clock.duration=120", "glbs.imposed_delay=" + d.str()});
}

using Fire = RunsFixture;

TEST_F(Fire, ATooShortImposedDelayFailsAndALargeOneSucceedsByCriterionAndByGroundTruth)
{
    const auto short_dir = run_dir("short");
    const auto long_dir = run_dir("long");
    sim::run_sim(sim_config(0.1), short_dir);
    sim::run_sim(sim_config(20.0), long_dir);
    const auto short_run = result_of(short_dir, sim_config(0.1));
    const auto long_run = result_of(long_dir, sim_config(20.0));
    EXPECT_FALSE(flag(short_run, "success", "criterion"));
    EXPECT_FALSE(flag(short_run, "success", "ground_truth"));
    EXPECT_EQ(at(short_run, "failure").string, "s_glbs_missed");
    EXPECT_TRUE(read_file(short_dir.fire_log()).find("fire_out") == std::string::npos) << "the fire still burns";
    EXPECT_TRUE(flag(long_run, "success", "criterion"));
    EXPECT_TRUE(flag(long_run, "success", "ground_truth"));
}

TEST_F(Fire, EveryDelayFromOneRunAgreesWithRealRunsAtThatDelay)
{
    const auto one = run_dir("one");
    sim::run_sim(sim_config(10.0), one);
    const auto sweep = result_of(one, sim_config(10.0), metrics::parse_delays("0.1:3.0:0.1"));
    for (double delay : {0.1, 0.5, 1.0, 1.4, 1.5, 2.0, 3.0}) {
        const auto dir = run_dir("d" + std::to_string(static_cast<int>(std::lround(delay * 10))));
        sim::run_sim(sim_config(delay), dir);
        const auto real = result_of(dir, sim_config(delay));
        const JsonValue* predicted = nullptr;
        for (const auto& row : at(sweep, "by_delay").array)
            if (std::abs(at(row, "delay").number - delay) < 1e-9)
                predicted = &row;
        ASSERT_NE(predicted, nullptr) << delay;
        EXPECT_EQ(at(*predicted, "criterion").boolean, flag(real, "success", "criterion")) << "Δt " << delay;
        EXPECT_EQ(at(*predicted, "ground_truth").boolean, flag(real, "success", "ground_truth")) << "Δt " << delay;
        EXPECT_NEAR(at(*predicted, "s_glbs_time").number, at(real, "s_glbs_time").number, 1e-6) << delay;
    }
}

TEST_F(Fire, FailuresAreResultsNotCrashes)
{
    // Too few robots for R_async (7): the swarm runs, the result says why nothing switched.
    const auto few = scenario({"swarm.robots=5", "clock.duration=60"});
    sim::run_sim(few, run_dir("few"));
    EXPECT_EQ(at(result_of(run_dir("few"), few), "failure").string, "too_few_robots");
    // A run too short to find the fire.
    const auto brief = scenario({"seed=" + std::to_string(seed), "clock.duration=0.2"});
    sim::run_sim(brief, run_dir("short"));
    const auto shortened = result_of(run_dir("short"), brief);
    EXPECT_EQ(at(shortened, "failure").string, "fire_not_found");
    EXPECT_EQ(at(at(shortened, "milestones"), "t_a1").kind, JsonValue::Kind::null);
}

// t_a1 is the first report of the fire the swarm acts on (issue 13): robot 0's made-up report
// at tick 0 when the swarm went there, the first real sighting when two witnesses kept it from
// counting.
TEST_F(Fire, ALieIsTheFirstReportOnlyWhenTheSwarmActsOnIt)
{
    const auto lied = [&](int witnesses) {
        const auto config = scenario({"clock.duration=150", "glbs.witnesses=" + std::to_string(witnesses),
                                      "byzantine=[{robot: 0, kind: false_fire}]"});
        const auto dir = run_dir("w" + std::to_string(witnesses));
        sim::run_sim(config, dir);
        return result_of(dir, config);
    };
    const auto paper = lied(1);
    EXPECT_TRUE(at(at(paper, "final_chain"), "fire_made_up").boolean);
    EXPECT_EQ(at(at(paper, "milestones"), "t_a1").number, 0.0);
    EXPECT_EQ(at(at(paper, "per_robot").array[0], "report").number, 0.0) << "the liar's, at tick 0";

    const auto defended = lied(2);
    EXPECT_FALSE(at(at(defended, "final_chain"), "fire_made_up").boolean);
    EXPECT_TRUE(flag(defended, "success", "ground_truth"));
    EXPECT_GT(at(at(defended, "milestones"), "t_a1").number, 0.0) << "a robot's own sighting, after the lie";
    EXPECT_EQ(at(at(defended, "per_robot").array[0], "report").number, 0.0) << "the liar's own first report";
}

} // namespace
} // namespace swarm::run::test
