// The in-process runner's core (run/sim/in_process_swarm.hpp): one step ticks the world and every
// robot once, in the world's phase order; the bus takes each chain message to its receiver, so
// linked robots end on one chain and unlinked ones do not; and a run is a function of its config.
#include "common/json.hpp"
#include "node/robot/event_fields.hpp"
#include "run/sim/in_process_swarm.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace swarm::sim {
namespace {

using run::test::scenario;

/// Every robot in one group for the whole run (`linked`), or each alone.
world::LinkScript links(std::size_t robots, bool linked)
{
    world::LinkScript script;
    world::LinkScript::Phase phase;
    if (linked)
        phase.groups.emplace_back();
    for (RobotId id = 0; id < robots; ++id) {
        if (!linked)
            phase.groups.emplace_back();
        phase.groups.back().push_back(id);
    }
    script.phases.push_back(phase);
    return script;
}

using run::test::read_lines;
using run::test::ScratchDir;
using run::test::test_run_id;

using Lines = std::vector<std::pair<RobotId, std::string>>;

/// Every event line the swarm's robots wrote into `dir`, robot by robot.
Lines event_lines(const run::RunDir& dir, std::size_t robots)
{
    Lines lines;
    for (RobotId id = 0; id < robots; ++id)
        for (auto& line : read_lines(dir.event_log(id)))
            lines.emplace_back(id, std::move(line));
    return lines;
}

/// Runs the whole duration of `config` into `dir`; its event lines.
Lines run(const ScenarioConfig& config, const run::RunDir& dir, std::optional<world::LinkScript> script = std::nullopt)
{
    InProcessSwarm swarm(config, dir, test_run_id, std::move(script));
    while (swarm.step()) {
    }
    return event_lines(dir, config.swarm.robots);
}

std::vector<std::string> split_tabs(const std::string& line)
{
    std::vector<std::string> fields(1);
    for (const char c : line)
        if (c == '\t')
            fields.emplace_back();
        else
            fields.back() += c;
    return fields;
}

TEST(InProcessSwarm, AStepTicksTheWorldTracesEveryRobotOnceInIdOrderAndLogsThatTicksEvents)
{
    const auto config = scenario({"swarm.robots=5"});
    const ScratchDir scratch;
    const auto dir = scratch.run_dir();
    InProcessSwarm swarm(config, dir, test_run_id);
    ASSERT_EQ(swarm.robot_count(), 5u);
    std::size_t event_lines_checked = 0;
    std::vector<std::size_t> lines_seen(5, 0);
    for (Tick k = 0; k < 30; ++k) {
        std::vector<Pose> before;
        for (RobotId id = 0; id < 5; ++id)
            before.push_back(swarm.world().pose(id));
        ASSERT_TRUE(swarm.step());
        EXPECT_EQ(swarm.world().tick(), k + 1);

        // The tick's trace rows are on disk: one per robot, in id order, with the pose it sensed.
        const auto trace = read_lines(dir.trace());
        ASSERT_EQ(trace.size(), 1u + 5u * (k + 1)) << "a header, then a row per robot per tick";
        for (RobotId id = 0; id < 5; ++id) {
            const auto row = split_tabs(trace[1 + 5 * k + id]);
            ASSERT_EQ(row.size(), 6u) << trace[1 + 5 * k + id];
            EXPECT_EQ(row[0], std::to_string(k));
            EXPECT_EQ(row[1], std::to_string(id));
            EXPECT_NEAR(std::stod(row[2]), before[id].x, 1e-6) << "the pose the robot sensed, before it moves";
            EXPECT_NEAR(std::stod(row[3]), before[id].y, 1e-6);
        }
        // So are the tick's event lines, each of this tick.
        for (RobotId id = 0; id < 5; ++id) {
            const auto lines = read_lines(dir.event_log(id));
            for (std::size_t n = lines_seen[id]; n < lines.size(); ++n) {
                ++event_lines_checked;
                JsonValue event;
                ASSERT_NO_THROW(event = parse_json(lines[n])) << id << ": " << lines[n];
                const JsonValue* event_tick = event.find(robot::fields::tick);
                ASSERT_NE(event_tick, nullptr) << id << ": " << lines[n];
                EXPECT_EQ(event_tick->kind, JsonValue::Kind::integer) << lines[n];
                EXPECT_EQ(event_tick->integer, static_cast<std::int64_t>(k)) << id << ": the line of another tick";
            }
            lines_seen[id] = lines.size();
        }
    }
    EXPECT_GT(event_lines_checked, 0u) << "no event line was checked";
}

TEST(InProcessSwarm, RoutesChainMessagesSoThatLinkedRobotsEndOnOneChain)
{
    const auto config = scenario({"swarm.robots=6", "comm.profile=ideal", "clock.duration=30", "chain.seal_until=20"});
    const ScratchDir scratch;
    InProcessSwarm swarm(config, scratch.run_dir(), test_run_id, links(6, true));
    while (swarm.step()) {
    }
    const auto lines = event_lines(scratch.run_dir(), 6);
    std::set<RobotId> received;
    for (const auto& [id, line] : lines)
        if (line.find("\"in\":0,") == std::string::npos)
            received.insert(id);
    EXPECT_EQ(received.size(), 6u) << "every robot was sent messages";
    const auto& head = swarm.robot(0).chain().tree();
    EXPECT_EQ(head.height(), 9u) << "a block every 2 s, the last at 18 s";
    for (RobotId id = 1; id < 6; ++id)
        EXPECT_EQ(swarm.robot(id).chain().tree().head_hash(), head.head_hash()) << id;
}

TEST(InProcessSwarm, RobotsWithoutLinksEachSealAChainOfTheirOwn)
{
    const auto config = scenario({"swarm.robots=3", "comm.profile=ideal", "clock.duration=10"});
    const ScratchDir scratch;
    InProcessSwarm swarm(config, scratch.run_dir(), test_run_id, links(3, false));
    while (swarm.step()) {
    }
    for (const auto& [id, line] : event_lines(scratch.run_dir(), 3))
        EXPECT_NE(line.find("\"in\":0,\"out\":0"), std::string::npos) << id << ": " << line;
    std::set<chain::Hash> heads;
    for (RobotId id = 0; id < 3; ++id)
        heads.insert(swarm.robot(id).chain().tree().head_hash());
    EXPECT_EQ(heads.size(), 3u);
}

TEST(InProcessSwarm, TheSameConfigAndSeedGiveTheSameEventLines)
{
    const auto config = scenario({"clock.duration=60"});
    const ScratchDir scratch;
    const auto lines = run(config, scratch.run_dir("first"));
    EXPECT_GT(lines.size(), 1000u);
    EXPECT_EQ(lines, run(config, scratch.run_dir("second")));
    EXPECT_NE(lines, run(scenario({"clock.duration=60", "seed=3"}), scratch.run_dir("other_seed")));
}

} // namespace
} // namespace swarm::sim
