// The in-process runner's core (run/sim/in_process_swarm.hpp): one step ticks the world and every
// robot once, in the world's phase order; the bus takes each chain message to its receiver, so
// linked robots end on one chain and unlinked ones do not; and a run is a function of its config.
#include "common/json.hpp"
#include "node/robot/event_fields.hpp"
#include "node/robot/run_chain.hpp"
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

InProcessSwarm make_swarm(const ScenarioConfig& config, std::optional<world::LinkScript> script = std::nullopt)
{
    auto identity = robot::run_chain(config);
    return InProcessSwarm(config, identity.genesis, std::move(identity.keys), std::move(script));
}

using Lines = std::vector<std::pair<RobotId, std::string>>;

/// Runs the whole duration; every event line in the order the swarm gives them.
Lines run(InProcessSwarm& swarm, const ScenarioConfig& config)
{
    Lines lines;
    while (swarm.world().tick() < config.total_ticks())
        swarm.step([](Tick, RobotId, const Pose&, Behaviour) {},
                   [&](RobotId id, const std::string& line) { lines.emplace_back(id, line); });
    return lines;
}

TEST(InProcessSwarm, AStepTicksTheWorldTracesEveryRobotOnceInIdOrderAndLogsThatTicksEvents)
{
    const auto config = scenario({"swarm.robots=5"});
    auto swarm = make_swarm(config);
    ASSERT_EQ(swarm.robot_count(), 5u);
    std::size_t event_lines = 0;
    for (Tick k = 0; k < 30; ++k) {
        std::vector<RobotId> traced;
        swarm.step(
            [&](Tick tick, RobotId id, const Pose& pose, Behaviour) {
                EXPECT_EQ(tick, k);
                EXPECT_EQ(pose, swarm.world().pose(id)) << "the pose the robot sensed, before it moves";
                traced.push_back(id);
            },
            [&](RobotId id, const std::string& line) {
                ++event_lines;
                JsonValue event;
                ASSERT_NO_THROW(event = parse_json(line)) << id << ": " << line;
                const JsonValue* event_tick = event.find(robot::fields::tick);
                ASSERT_NE(event_tick, nullptr) << id << ": " << line;
                EXPECT_EQ(event_tick->kind, JsonValue::Kind::integer) << line;
                EXPECT_EQ(event_tick->integer, static_cast<std::int64_t>(k)) << id << ": the line of another tick";
            });
        EXPECT_EQ(traced, (std::vector<RobotId>{0, 1, 2, 3, 4}));
        EXPECT_EQ(swarm.world().tick(), k + 1);
    }
    EXPECT_GT(event_lines, 0u) << "no event line was checked";
}

TEST(InProcessSwarm, RoutesChainMessagesSoThatLinkedRobotsEndOnOneChain)
{
    const auto config = scenario({"swarm.robots=6", "comm.profile=ideal", "clock.duration=30", "chain.seal_until=20"});
    auto swarm = make_swarm(config, links(6, true));
    const auto lines = run(swarm, config);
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
    auto swarm = make_swarm(config, links(3, false));
    for (const auto& [id, line] : run(swarm, config))
        EXPECT_NE(line.find("\"in\":0,\"out\":0"), std::string::npos) << id << ": " << line;
    std::set<chain::Hash> heads;
    for (RobotId id = 0; id < 3; ++id)
        heads.insert(swarm.robot(id).chain().tree().head_hash());
    EXPECT_EQ(heads.size(), 3u);
}

TEST(InProcessSwarm, TheSameConfigAndSeedGiveTheSameEventLines)
{
    const auto config = scenario({"clock.duration=60"});
    auto first = make_swarm(config);
    auto second = make_swarm(config);
    const auto lines = run(first, config);
    EXPECT_GT(lines.size(), 1000u);
    EXPECT_EQ(lines, run(second, config));
    auto other_seed = make_swarm(scenario({"clock.duration=60", "seed=3"}));
    EXPECT_NE(lines, run(other_seed, config));
}

} // namespace
} // namespace swarm::sim
