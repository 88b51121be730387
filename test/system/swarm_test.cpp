// The real processes over real DDS: swarm-world + swarm-node × N, started by launch/swarm.sh.
#include "run_helpers.hpp"
#include "world/io/log_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <signal.h>

namespace swarm::systest {
namespace {

namespace summary_key = world::summary_fields;

constexpr double body_radius = 0.035; // config/default.yaml robot.body_radius

std::vector<std::string> small_swarm(int robots, double duration, std::uint64_t seed)
{
    return {"swarm.robots=" + std::to_string(robots), "arena.area=2", "clock.duration=" + std::to_string(duration),
            "seed=" + std::to_string(seed), "dds.domain=" + std::to_string(random_domain())};
}

std::map<std::uint64_t, std::vector<TraceRow>> by_tick(const std::vector<TraceRow>& rows)
{
    std::map<std::uint64_t, std::vector<TraceRow>> ticks;
    for (const auto& r : rows)
        ticks[r.tick].push_back(r);
    return ticks;
}

TEST(Swarm, FiveRobotsMoveForThirtySecondsInsideTheArenaWithoutOverlapAndAcknowledgeEveryTick)
{
    const auto runs = runs_root("five_robots");
    const auto run = run_swarm(runs, "run", small_swarm(5, 30.0, 7));
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");

    const auto summary = read_file(run.dir + "/world-summary.json");
    EXPECT_EQ(summary_values(summary, summary_key::ticks), std::vector<double>{300});
    EXPECT_EQ(summary_values(summary, summary_key::acknowledged), std::vector<double>(5, 300)) << summary;
    EXPECT_TRUE(summary_values(summary, summary_key::dead).empty()) << summary;

    const auto ticks = by_tick(read_trace(run.dir + "/trace.tsv"));
    ASSERT_EQ(ticks.size(), 300u);
    const double half = std::sqrt(2.0) / 2.0;
    for (const auto& [tick, rows] : ticks) {
        ASSERT_EQ(rows.size(), 5u) << "tick " << tick;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            EXPECT_LE(std::abs(rows[i].x), half - body_radius + 1e-6) << "tick " << tick;
            EXPECT_LE(std::abs(rows[i].y), half - body_radius + 1e-6) << "tick " << tick;
            for (std::size_t j = i + 1; j < rows.size(); ++j)
                EXPECT_GE(std::hypot(rows[i].x - rows[j].x, rows[i].y - rows[j].y), 2 * body_radius - 1e-6)
                    << "robots " << i << " and " << j << " overlap at tick " << tick;
        }
    }
    const auto& first = ticks.begin()->second;
    const auto& last = ticks.rbegin()->second;
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_GT(std::hypot(last[i].x - first[i].x, last[i].y - first[i].y), 0.05) << "robot " << i << " did not move";
    EXPECT_TRUE(run.shm_left.find("fastrtps_") == std::string::npos) << "left in /dev/shm:\n" << run.shm_left;
}

TEST(Swarm, LockstepRunsAreAFunctionOfConfigAndSeed)
{
    const auto runs = runs_root("determinism");
    const auto a = run_swarm(runs, "a", small_swarm(5, 10.0, 3));
    const auto b = run_swarm(runs, "b", small_swarm(5, 10.0, 3));
    const auto c = run_swarm(runs, "c", small_swarm(5, 10.0, 4));
    ASSERT_EQ(a.status, 0);
    ASSERT_EQ(b.status, 0);
    ASSERT_EQ(c.status, 0);
    const auto trace_a = read_file(a.dir + "/trace.tsv");
    ASSERT_GT(trace_a.size(), 1000u);
    EXPECT_TRUE(trace_a == read_file(b.dir + "/trace.tsv")) << "same seed, different traces";
    EXPECT_FALSE(trace_a == read_file(c.dir + "/trace.tsv")) << "another seed, same trace";
}

TEST(Swarm, AKilledNodeIsDeclaredDeadAndTheWorldGoesOn)
{
    const auto runs = runs_root("dead_robot");
    // 4 robots step thousands of ticks a wall second: a long run, so the kill lands inside it.
    auto sets = small_swarm(4, 300.0, 5);
    sets.push_back("clock.dead_robot_timeout=1.5");
    const auto pid = start_swarm(runs, "run", sets);
    const auto dir = runs + "/run";
    // 4 robots per tick: wait until tick 50 is in the trace, then kill robot 2 without warning.
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + 4 * 50, 60.0));
    const auto pids = read_pids(dir);
    ASSERT_EQ(pids.count("node-2"), 1u);
    ASSERT_EQ(kill(pids.at("node-2"), SIGKILL), 0);
    const auto run = wait_swarm(pid, runs, "run");
    ASSERT_EQ(run.status, 0) << read_file(dir + "/logs/world.log");

    const auto summary = read_file(dir + "/world-summary.json");
    EXPECT_EQ(summary_values(summary, summary_key::ticks), std::vector<double>{3000});
    EXPECT_EQ(summary_values(summary, summary_key::dead), std::vector<double>{2});
    const auto acked = summary_values(summary, summary_key::acknowledged);
    ASSERT_EQ(acked.size(), 4u);
    EXPECT_EQ(acked[0], 3000);
    EXPECT_LT(acked[2], 3000);
    EXPECT_EQ(acked[3], 3000);
    // Its body stays where it died.
    const auto ticks = by_tick(read_trace(dir + "/trace.tsv"));
    const auto died = static_cast<std::uint64_t>(summary_values(summary, summary_key::died_at).at(0));
    EXPECT_DOUBLE_EQ(ticks.at(died + 1)[2].x, ticks.rbegin()->second[2].x);
    EXPECT_TRUE(run.shm_left.find("fastrtps_") == std::string::npos) << "left in /dev/shm:\n" << run.shm_left;
}

TEST(Swarm, CtrlCStopsEveryProcessAndLeavesNoSharedMemory)
{
    const auto runs = runs_root("ctrl_c");
    const auto pid = start_swarm(runs, "run", small_swarm(4, 600.0, 6));
    const auto dir = runs + "/run";
    ASSERT_TRUE(wait_for_file_lines(dir + "/trace.tsv", 1 + 4 * 20, 60.0));
    const auto pids = read_pids(dir);
    ASSERT_EQ(pids.size(), 5u);
    ASSERT_EQ(kill(-pid, SIGINT), 0); // the terminal sends SIGINT to the whole foreground group
    const auto run = wait_swarm(pid, runs, "run");
    EXPECT_NE(run.status, 0);
    for (const auto& [what, p] : pids)
        EXPECT_NE(kill(p, 0), 0) << what << " (pid " << p << ") is still running";
    EXPECT_TRUE(read_file(dir + "/world-summary.json").find("\"interrupted\":true") != std::string::npos);
    EXPECT_TRUE(run.shm_left.find("fastrtps_") == std::string::npos) << "left in /dev/shm:\n" << run.shm_left;
}

TEST(Swarm, RealtimeModeTicksOnTheWallClockAndRobotsMove)
{
    const auto runs = runs_root("realtime");
    auto sets = small_swarm(4, 5.0, 8);
    sets.push_back("clock.mode=realtime");
    const auto run = run_swarm(runs, "run", sets);
    ASSERT_EQ(run.status, 0) << read_file(run.dir + "/logs/world.log");
    const auto summary = read_file(run.dir + "/world-summary.json");
    EXPECT_EQ(summary_values(summary, summary_key::ticks), std::vector<double>{50});
    // The world waited for the wall clock: 5 s of sim time take 5 wall s, where a lockstep run of
    // 4 robots is over in a fraction of a second. A lower bound only: a busy machine makes it
    // slower, never faster.
    const auto wall = summary_values(summary, summary_key::wall_seconds);
    ASSERT_EQ(wall.size(), 1u) << summary;
    EXPECT_GE(wall[0], 4.9) << "realtime ran faster than the wall clock: it did not wait for it";
    EXPECT_TRUE(summary_values(summary, summary_key::dead).empty()) << summary;
    const auto ticks = by_tick(read_trace(run.dir + "/trace.tsv"));
    ASSERT_EQ(ticks.size(), 50u);
    const auto& first = ticks.begin()->second;
    const auto& last = ticks.rbegin()->second;
    double moved = 0;
    for (std::size_t i = 0; i < 4; ++i)
        moved += std::hypot(last[i].x - first[i].x, last[i].y - first[i].y);
    EXPECT_GT(moved, 0.05) << "nobody moved: realtime commands did not reach the world";
}

TEST(Swarm, ABadConfigIsRefusedBeforeAnyProcessStarts)
{
    const auto runs = runs_root("bad_config");
    const auto run = run_swarm(runs, "run", {"arena.aera=14"});
    EXPECT_EQ(run.status, 1);
    EXPECT_FALSE(std::ifstream(run.dir + "/pids").good());
}

} // namespace
} // namespace swarm::systest
