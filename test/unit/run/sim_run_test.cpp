// run_sim (run/sim/sim_run.hpp), swarm-sim's body: the files it writes where run::RunDir names
// them, the run's length with and without --stop-after-ready, and the Outcome that decides when
// a stopped run has seen every milestone; and RunDir's paths themselves.
#include "node/robot/run_chain.hpp"
#include "run/metrics/heads.hpp"
#include "run/sim/sim_run.hpp"
#include "run_fixture.hpp"

#include "common/json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

namespace swarm::sim {
namespace {

namespace fs = std::filesystem;
using run::test::read_file;
using run::test::read_lines;
using run::test::scenario;
using RunSim = run::test::RunsFixture;

TEST(RunDir, NamesEveryFileOfARunUnderItsRoot)
{
    const run::RunDir dir("/runs/r1");
    EXPECT_EQ(dir.root(), fs::path("/runs/r1"));
    EXPECT_EQ(dir.config(), fs::path("/runs/r1/config.yaml"));
    EXPECT_EQ(dir.keys(), fs::path("/runs/r1/keys"));
    EXPECT_EQ(dir.key(3), fs::path("/runs/r1/keys/robot-3.pem"));
    EXPECT_EQ(dir.genesis(), fs::path("/runs/r1/genesis.yaml"));
    EXPECT_EQ(dir.events(), fs::path("/runs/r1/events"));
    EXPECT_EQ(dir.event_log(12), fs::path("/runs/r1/events/node-12.jsonl"));
    EXPECT_EQ(dir.stats(12), fs::path("/runs/r1/events/node-12.stats.json"));
    EXPECT_EQ(dir.trace(), fs::path("/runs/r1/trace.tsv"));
    EXPECT_EQ(dir.fire_log(), fs::path("/runs/r1/fire.jsonl"));
    EXPECT_EQ(dir.world_summary(), fs::path("/runs/r1/world-summary.json"));
    EXPECT_EQ(dir.heads(), fs::path("/runs/r1/heads.txt"));
    EXPECT_EQ(dir.result(), fs::path("/runs/r1/result.json"));
}

TEST_F(RunSim, WritesTheFilesItsRunDirNamesAndNothingElse)
{
    const auto config = scenario({"swarm.robots=4", "clock.duration=5"});
    const auto dir = run_dir("run");
    const auto result = run_sim(config, dir);
    EXPECT_EQ(result.ticks, 50u);
    EXPECT_FALSE(result.ready_tick);

    std::set<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir.root()))
        if (entry.is_regular_file())
            files.insert(entry.path());
    std::set<fs::path> expected{dir.config(), dir.run_id(), dir.trace(), dir.fire_log(), dir.arena(), dir.heads()};
    for (RobotId id = 0; id < 4; ++id) {
        expected.insert(dir.event_log(id));
        expected.insert(dir.block_store(id));
    }
    EXPECT_EQ(files, expected) << "no keys, genesis or world summary: the chain identity stays in memory";

    EXPECT_EQ(to_yaml(load_config(dir.config().string())), to_yaml(config)) << "the effective config";
    const auto arena = parse_json(read_lines(dir.arena()).at(0));
    EXPECT_DOUBLE_EQ(arena.find("half_side")->number, config.arena.side() / 2) << "the walls, for pictures";
    EXPECT_DOUBLE_EQ(arena.find("fire")->find("radius")->number, config.fire.diameter / 2);
    EXPECT_EQ(read_lines(dir.trace()).size(), 1u + 4u * 50u) << "a header, then a row per robot per tick";
    const auto identity = robot::run_chain(config);
    for (RobotId id = 0; id < 4; ++id) {
        const auto lines = read_lines(dir.event_log(id));
        ASSERT_FALSE(lines.empty());
        EXPECT_EQ(lines.back().rfind("{\"tick\":49,\"final\":{", 0), 0u) << lines.back();
        EXPECT_NE(lines.back().find(chain::to_hex(identity.keys[id].address())), std::string::npos) << "robot K's key";
    }
    EXPECT_EQ(read_file(dir.heads()), metrics::heads_text(dir, 4));
}

TEST_F(RunSim, StoppingAfterReadinessEndsTheRunThatLongAfterTheReadyTickWithTheFullRunsPrefix)
{
    const auto config = scenario({"seed=2", "clock.duration=120"});
    const auto full = run_sim(config, run_dir("full"));
    EXPECT_EQ(full.ticks, config.total_ticks());
    SimOptions options;
    options.stop_after_ready = 50;
    const auto stopped = run_sim(config, run_dir("stopped"), options);
    ASSERT_TRUE(stopped.ready_tick);
    ASSERT_LT(stopped.ticks, config.total_ticks());
    EXPECT_GE(stopped.ticks, *stopped.ready_tick + 50 + 1) << "ticks 0 .. ready + 50 have run";

    const auto trace = read_file(run_dir("stopped").trace());
    EXPECT_EQ(read_file(run_dir("full").trace()).substr(0, trace.size()), trace) << "the same run, cut short";
    const auto result = run::test::result_of(run_dir("stopped"), config);
    const auto& milestones = run::test::at(result, "milestones");
    EXPECT_NEAR(run::test::at(milestones, "t_s2").number, static_cast<double>(*stopped.ready_tick) * 0.1, 1e-9);
    for (const auto* key : {"t_a3", "t_s3"})
        EXPECT_NE(run::test::at(milestones, key).kind, JsonValue::Kind::null) << key << " reached before the stop";
}

TEST(Outcome, AFreshSwarmHasNoReadyTickAndASwarmTooSmallForRAsyncNeverSettles)
{
    const auto config = scenario({"swarm.robots=5", "clock.duration=60"});
    const run::test::ScratchDir scratch;
    InProcessSwarm swarm(config, scratch.run_dir(), run::test::test_run_id);
    Outcome outcome(swarm, config.glbs);
    EXPECT_FALSE(outcome.update(swarm, 0));
    EXPECT_FALSE(outcome.ready_tick());
    while (swarm.step()) {
        ASSERT_FALSE(outcome.update(swarm, swarm.world().tick() - 1));
        ASSERT_FALSE(outcome.ready_tick());
    }
}

TEST(Outcome, SettlesAtOrAfterTheTickSomeRobotFirstHeldTheReadyBlock)
{
    const auto config = scenario({"seed=2", "clock.duration=120"});
    const run::test::ScratchDir scratch;
    InProcessSwarm swarm(config, scratch.run_dir(), run::test::test_run_id);
    Outcome outcome(swarm, config.glbs);
    std::optional<Tick> settled_at;
    while (!settled_at && swarm.step()) {
        const Tick k = swarm.world().tick() - 1;
        if (outcome.update(swarm, k))
            settled_at = k;
    }
    ASSERT_TRUE(settled_at) << "seed 2 puts the fire out in 120 s";
    ASSERT_TRUE(outcome.ready_tick());
    EXPECT_LE(*outcome.ready_tick(), *settled_at);
}

} // namespace
} // namespace swarm::sim
