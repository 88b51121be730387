// RobotNode, one robot's mind stepped tick by tick on sensor readings and inboxes written by hand:
// what it commands, what it seals (Clique: a lone sealer is always in turn, one block a period),
// what it asks of the chain when its ground sensors see the fire, what it takes from a linked
// neighbour, and the event line that records each tick.
#include "node/chain/clique.hpp"
#include "node/robot/robot_node.hpp"
#include "node/robot/run_chain.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace swarm::robot {
namespace {

using Ground = std::array<double, ground_sensor_count>;
constexpr Ground white{1.0, 1.0, 1.0};
constexpr Ground black{0.0, 0.0, 0.0};

ScenarioConfig swarm_of(int robots)
{
    ScenarioConfig config;
    config.swarm.robots = robots;
    return config;
}

SensorReadings sensors(Tick tick, const Ground& ground = white, std::vector<RabReading> neighbours = {})
{
    SensorReadings s;
    s.tick = tick;
    s.pose = Pose{1.0, 1.0, 0.0};
    s.ground = ground;
    s.neighbours = std::move(neighbours);
    return s;
}

bool contains(const std::string& line, const std::string& part) { return line.find(part) != std::string::npos; }

class LoneRobot : public ::testing::Test {
protected:
    RobotStep step(const Ground& ground = white) { return robot.step(sensors(tick++, ground), {}); }

    ScenarioConfig config = swarm_of(1);
    RunChain identity = run_chain(config);
    RobotNode robot{config, identity.genesis, 0, identity.keys[0], FaultyMinds{}};
    Tick tick = 0;
};

TEST_F(LoneRobot, AQuietTickOnWhiteGroundExploresSendsNothingAndWritesNoLine)
{
    const auto out = step();
    EXPECT_EQ(out.actuation.behaviour, Behaviour::detect_fire);
    EXPECT_FALSE(out.actuation.water);
    EXPECT_TRUE(out.actuation.left_speed != 0.0 || out.actuation.right_speed != 0.0) << "it drives";
    EXPECT_TRUE(out.outbox.empty()) << "nobody to send to";
    EXPECT_EQ(out.event_line, "");
    EXPECT_EQ(robot.chain().tree().height(), 0u);
}

TEST_F(LoneRobot, SealsOneInTurnBlockEveryChainPeriod)
{
    const Tick period = 20; // chain.period 2 s at 0.1 s a tick
    std::vector<Tick> sealed_at;
    while (tick <= 5 * period) {
        const Tick k = tick;
        const auto out = step();
        if (contains(out.event_line, "\"sealed\"")) {
            sealed_at.push_back(k);
            const auto& head = robot.chain().tree().head().header;
            EXPECT_EQ(head.timestamp, k * 100) << "stamped with the sim time it was sealed at";
            EXPECT_EQ(head.difficulty, chain::difficulty_in_turn);
        }
    }
    EXPECT_EQ(sealed_at, (std::vector<Tick>{period, 2 * period, 3 * period, 4 * period, 5 * period}));
    EXPECT_EQ(robot.chain().tree().height(), 5u);
}

TEST_F(LoneRobot, ReportsAFireItsGroundSensorsSeeAndItsNextBlockRecordsIt)
{
    EXPECT_EQ(step(black).event_line,
              "{\"tick\":0,\"t_ms\":0,\"in\":0,\"out\":0,\"request\":[\"report_fire\"],\"report_at\":[1000,1000]}")
        << "where it stands, in mm";
    EXPECT_EQ(step().event_line,
              "{\"tick\":1,\"t_ms\":100,\"in\":0,\"out\":0,\"tx\":[{\"nonce\":0,\"call\":\"report_fire\"}]}")
        << "submitted in tick 0, reported as sent in the next step";
    while (tick < 20)
        EXPECT_EQ(step().event_line, "") << tick - 1;
    const auto sealing = step();
    const auto head = chain::to_hex(robot.chain().tree().head_hash());
    EXPECT_EQ(sealing.event_line, "{\"tick\":20,\"t_ms\":2000,\"in\":0,\"out\":0,\"head\":[{\"hash\":\"" + head +
                                      "\",\"height\":1,\"reorg\":false}],\"sealed\":[\"" + head +
                                      "\"],\"glbs\":[\"fire_known\",\"confirmed\"]}");
    const auto fire = robot.chain().tree().head_state().contract().fire(0);
    ASSERT_TRUE(fire);
    EXPECT_EQ(fire->location.x_mm, 1000) << "at its own position";
    EXPECT_EQ(fire->location.y_mm, 1000);
}

// Two robots linked over the ideal network: each robot's outbox is the other's next inbox.
TEST(RobotNode, TakesTheBlocksALinkedNeighbourSendsAndSealsInTurnOnTheSameChain)
{
    auto config = swarm_of(2);
    config.comm.setup_delay = config.comm.latency = config.comm.jitter = 0.0;
    const auto identity = run_chain(config);
    std::vector<std::unique_ptr<RobotNode>> robots;
    for (RobotId id = 0; id < 2; ++id)
        robots.push_back(std::make_unique<RobotNode>(config, identity.genesis, id, identity.keys[id], FaultyMinds{}));
    std::array<std::vector<sync::ChainMessage>, 2> inbox;
    std::array<std::size_t, 2> received{};
    for (Tick k = 0; k < 110; ++k) { // block 5 at tick 100 has reached both by 110
        std::array<std::vector<sync::ChainMessage>, 2> sent;
        for (RobotId id = 0; id < 2; ++id) {
            const RobotId other = 1 - id;
            auto out = robots[id]->step(sensors(k, white, {RabReading{other, 0.2, 0.0}}), std::move(inbox[id]));
            for (const auto& m : out.outbox)
                EXPECT_EQ(m.receiver, other);
            if (contains(out.event_line, "\"in\":") && !contains(out.event_line, "\"in\":0,"))
                ++received[id];
            sent[other] = std::move(out.outbox);
        }
        inbox = std::move(sent);
    }
    EXPECT_GT(received[0], 0u);
    EXPECT_GT(received[1], 0u);
    const auto& tree = robots[0]->chain().tree();
    EXPECT_EQ(tree.head_hash(), robots[1]->chain().tree().head_hash()) << "one chain";
    EXPECT_EQ(tree.height(), 5u) << "a block every period";
    EXPECT_EQ(tree.total_difficulty(), 5u * chain::difficulty_in_turn) << "each sealed in turn";
}

} // namespace
} // namespace swarm::robot
