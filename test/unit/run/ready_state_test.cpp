// Waiting longer must never make a run fail (issue 23): whole in-process runs of the default
// scenario, every Δt of Table 1 replayed from each (swarm-metrics' by_delay), under the paper's
// ready block and under glbs.ready_on: state.
#include "run/sim/sim_run.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::run::test {
namespace {

/// The fire went out at some Δt and not at a larger one.
bool not_monotone(const JsonValue& result)
{
    bool out_before = false;
    for (const auto& row : at(result, "by_delay").array) {
        const bool out = at(row, "ground_truth").boolean;
        if (out_before && !out)
            return true;
        out_before = out_before || out;
    }
    return false;
}

class ReadyOn : public RunsFixture {
protected:
    JsonValue run(std::uint64_t seed, const char* ready_on)
    {
        // At the largest Δt replayed, as a sweep runs: the replay is exact only up to the run's
        // own shot (docs/metrics.md).
        const auto config = scenario(
            {"seed=" + std::to_string(seed), std::string("glbs.ready_on=") + ready_on, "glbs.imposed_delay=30"});
        const auto dir = run_dir(std::string(ready_on) + std::to_string(seed));
        sim::SimOptions options;
        options.stop_after_ready = 400; // ticks: the largest Δt (30 s) and a margin, as a sweep runs
        sim::run_sim(config, dir, options);
        return result_of(dir, config);
    }
};

TEST_F(ReadyOn, ThePapersReadyBlockSplitsTheShotWhereTheReadyStateDoesNot)
{
    // Seed 4: the fire group's ready block loses to the majority's chain during the wait, and the
    // majority's chain carries the same arrivals a block later. Waiting on the block, the robots
    // that had reorganised when their trigger came stopped waiting while the others shot.
    const auto block = run(4, "block");
    EXPECT_TRUE(not_monotone(block));
    EXPECT_EQ(at(at(block, "success"), "contradicted").kind, JsonValue::Kind::null);
    const auto state = run(4, "state");
    EXPECT_FALSE(not_monotone(state));
    EXPECT_EQ(at(at(state, "success"), "contradicted").number, 0.0) << "no reorg changed the ready state";
    EXPECT_TRUE(at(at(state, "by_delay").array.back(), "ground_truth").boolean) << "out at Δt = 30 s";
}

TEST_F(ReadyOn, EveryRunThatNoReorgContradictedPutsTheFireOutAtEveryLargerDelayOnceItDid)
{
    // The property over seeds: a success at some Δt implies success at every larger Δt, unless a
    // reorg took a held ready state away (no finality: a chain with other arrivals can win
    // while the robots wait, and its robots learn it over a block's spread, so a trigger inside
    // that spread splits them). Seeds 4 and 5 split on the paper's block; seed 8 is contradicted.
    int contradicted = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const auto result = run(seed, "state");
        const auto robots = at(at(result, "success"), "contradicted").number;
        contradicted += robots > 0;
        if (robots == 0) {
            EXPECT_FALSE(not_monotone(result)) << "seed " << seed;
        }
    }
    EXPECT_LT(contradicted, 8) << "a property of no run is no property";
}

// A member of R_sync that signs its own lie (false_countdown: a count of 0 from its first
// countdown on) under the local trigger. Robot 1 is in R_sync and no extinguisher in the default
// scenario. The others refuse every count below what their own gate and the slack allow, so no
// robot shoots before every extinguisher holds the ready state; the lie still moves the shot a
// tick or two earlier for those who hear it first, one tick apart: the world's one-tick window
// sees two steps, a window of one tick (fire.shot_window 0.1 s) one shot.
TEST_F(ReadyOn, ASignedFalseCountdownIsRefusedAtTheGateAndSplitsTheShotByOneTickAtMost)
{
    const auto run_with = [&](const char* window, const char* name) {
        const auto config =
            scenario({"glbs.trigger=local", "glbs.ready_on=state", "clock.duration=150",
                      std::string("fire.shot_window=") + window, "byzantine=[{robot: 1, kind: false_countdown}]"});
        const auto dir = run_dir(name);
        sim::run_sim(config, dir);
        return std::pair{result_of(dir, config), dir};
    };
    const auto [strict, dir] = run_with("0", "strict");
    EXPECT_NE(read_file(dir.event_log(1)).find(R"("false_countdown":1)"), std::string::npos) << "the liar lied";
    std::string honest;
    for (int id = 0; id < 21; ++id)
        if (id != 1)
            honest += read_file(dir.event_log(id));
    EXPECT_NE(honest.find(R"("countdown_refused":{"outsider":0,"too_low":1})"), std::string::npos);
    const auto& success = at(strict, "success");
    EXPECT_EQ(at(success, "shooters").number, 4.0) << "only the extinguishers shoot";
    EXPECT_LE(at(success, "shot_spread").number, 0.1 + 1e-9) << "one tick at most";
    const auto [tolerant, _] = run_with("0.1", "tolerant");
    EXPECT_TRUE(at(at(tolerant, "success"), "ground_truth").boolean);
}

} // namespace
} // namespace swarm::run::test
