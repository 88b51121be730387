// A swarm that picks its own Δt (glbs.imposed_delay: auto, issue 27): whole in-process runs of
// the default scenario. Every member of R_sync proposes a Δt with its arrival, the robots at the
// fire shoot at the one their R_sync chose, and the metrics report that run's outcome and Δt.
#include "node/chain/contract.hpp"
#include "run/sim/sim_run.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace swarm::run::test {
namespace {

class AutoDelay : public RunsFixture {};

/// Each robot's proposal, said once, with its first arrival.
std::map<int, chain::TimestampMs> proposals(const RunDir& dir, int robots)
{
    std::map<int, chain::TimestampMs> proposed;
    for (int id = 0; id < robots; ++id)
        for (const auto& line : read_lines(dir.event_log(static_cast<RobotId>(id)))) {
            const auto event = parse_json(line);
            if (const JsonValue* p = event.find("delay_proposal_ms")) {
                EXPECT_FALSE(proposed.contains(id)) << "robot " << id << " proposed twice";
                proposed[id] = static_cast<chain::TimestampMs>(p->number);
            }
        }
    return proposed;
}

/// The proposals of the final R_sync's members, by robot id.
std::map<int, chain::TimestampMs> r_sync_proposals(const JsonValue& result,
                                                   const std::map<int, chain::TimestampMs>& all)
{
    std::map<int, chain::TimestampMs> out;
    for (const auto& robot : at(result, "per_robot").array)
        if (at(robot, "in_r_sync").boolean) {
            const int id = static_cast<int>(at(robot, "id").number);
            EXPECT_TRUE(all.contains(id)) << "robot " << id << " of R_sync proposed nothing";
            if (all.contains(id))
                out[id] = all.at(id);
        }
    return out;
}

std::vector<chain::TimestampMs> values(const std::map<int, chain::TimestampMs>& by_robot)
{
    std::vector<chain::TimestampMs> out;
    for (const auto& [id, v] : by_robot)
        out.push_back(v);
    return out;
}

chain::DelayBounds bounds_of(const ScenarioConfig& config)
{
    const auto ms = [](double seconds) { return static_cast<chain::TimestampMs>(std::llround(seconds * 1000.0)); };
    return chain::DelayBounds{ms(config.glbs.delay_bounds[0]), ms(config.glbs.delay_bounds[1])};
}

TEST_F(AutoDelay, TheRobotsShootAtTheDelayTheirRSyncChoseAndTheMetricsSayWhichAndWhen)
{
    const auto config = scenario({"glbs.imposed_delay=auto"});
    const auto dir = run_dir("auto");
    sim::run_sim(config, dir, {});
    const auto result = result_of(dir, config);

    const auto r_sync = r_sync_proposals(result, proposals(dir, config.swarm.robots));
    ASSERT_EQ(r_sync.size(), static_cast<std::size_t>(config.glbs.r_sync()));
    const auto chosen = chain::chosen_delay_ms(values(r_sync), bounds_of(config));
    EXPECT_GT(chosen, 2000u) << "the swarm measured some lag";

    EXPECT_TRUE(at(result, "auto_delay").boolean);
    EXPECT_DOUBLE_EQ(at(result, "imposed_delay").number, static_cast<double>(chosen) / 1000.0);
    EXPECT_TRUE(at(result, "by_delay").array.empty()) << "no Δt to replay: the swarm chose its own";
    // The paper's trigger under ready_on: state, at the chosen Δt (docs/metrics.md).
    const auto& m = at(result, "milestones");
    const double d = static_cast<double>(chosen) / 1000.0;
    EXPECT_NEAR(at(m, "trigger").number,
                std::max(at(m, "t_s1").number + d, at(m, "t_s2").number + std::min(d, config.chain.period)), 1e-9);
    const auto& success = at(result, "success");
    EXPECT_TRUE(at(success, "ground_truth").boolean);
    EXPECT_TRUE(at(success, "criterion").boolean);
    EXPECT_EQ(at(success, "shot_spread").number, 0.0);
    // The world put the fire out when the trigger came: the shot is the chosen Δt's.
    const auto fire = read_lines(dir.root() / "fire.jsonl");
    ASSERT_FALSE(fire.empty());
    EXPECT_NEAR(at(parse_json(fire.back()), "tick").number * config.clock.tick, at(m, "trigger").number, 1e-6);
}

// Two liars of R_sync's six (false_delay: their arrivals propose 0) move the chosen Δt only
// within the honest proposals: the upper median needs three to reach an end. Robots 1 and 16 are
// in R_sync and no extinguisher in the default scenario.
TEST_F(AutoDelay, TwoMembersOfRSyncProposingNoDelayMoveItOnlyWithinTheHonestProposals)
{
    const auto config = scenario(
        {"glbs.imposed_delay=auto", "byzantine=[{robot: 1, kind: false_delay}, {robot: 16, kind: false_delay}]"});
    const auto dir = run_dir("liars");
    sim::run_sim(config, dir, {});
    const auto result = result_of(dir, config);
    for (const int liar : {1, 16})
        EXPECT_NE(read_file(dir.event_log(static_cast<RobotId>(liar))).find(R"("false_delay":1)"), std::string::npos)
            << "robot " << liar << " did not lie";
    auto r_sync = r_sync_proposals(result, proposals(dir, config.swarm.robots));
    ASSERT_EQ(r_sync.size(), static_cast<std::size_t>(config.glbs.r_sync()));
    ASSERT_TRUE(r_sync.contains(1) && r_sync.contains(16)) << "the liars are not in R_sync: the test says nothing";
    EXPECT_EQ(r_sync[1], 0u);
    EXPECT_EQ(r_sync[16], 0u);
    const auto chosen = chain::chosen_delay_ms(values(r_sync), bounds_of(config));
    EXPECT_DOUBLE_EQ(at(result, "imposed_delay").number, static_cast<double>(chosen) / 1000.0);
    r_sync.erase(1);
    r_sync.erase(16);
    const auto honest = values(r_sync);
    EXPECT_GE(chosen, *std::min_element(honest.begin(), honest.end()));
    EXPECT_LE(chosen, *std::max_element(honest.begin(), honest.end()));
    EXPECT_TRUE(at(at(result, "success"), "ground_truth").boolean);
}

} // namespace
} // namespace swarm::run::test
