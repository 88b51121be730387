#include "node/controller/controller.hpp"
#include "node/controller/random_walk.hpp"

#include <gtest/gtest.h>

namespace swarm::controller {
namespace {

using Proximity = std::array<double, proximity_sensor_count>;

RandomWalk make_walk(std::uint64_t seed = 1)
{
    return RandomWalk(RandomWalk::params_from(ScenarioConfig{}), Rng(seed));
}

Proximity only(std::size_t sensor, double value)
{
    Proximity p{};
    p[sensor] = value;
    return p;
}

TEST(RandomWalk, StartsWithAStraightLegAtCruiseSpeed)
{
    auto walk = make_walk();
    EXPECT_EQ(walk.state(), RandomWalk::State::straight);
    const auto w = walk.step(Proximity{});
    EXPECT_DOUBLE_EQ(w.left, ScenarioConfig{}.robot.cruise_speed);
    EXPECT_DOUBLE_EQ(w.right, ScenarioConfig{}.robot.cruise_speed);
}

TEST(RandomWalk, AlternatesLegsOfExponentialMeanAndTurnsInPlace)
{
    auto walk = make_walk(7);
    std::uint64_t straight_ticks = 0, legs = 0, turn_ticks = 0, turns = 0;
    auto last = walk.state();
    for (int k = 0; k < 200000; ++k) {
        const auto w = walk.step(Proximity{});
        if (walk.state() == RandomWalk::State::turn) {
            EXPECT_DOUBLE_EQ(w.left, -w.right); // in place
            ++turn_ticks;
        } else {
            EXPECT_DOUBLE_EQ(w.left, w.right);
            ++straight_ticks;
        }
        if (walk.state() != last) {
            (walk.state() == RandomWalk::State::turn ? turns : legs) += 1;
            last = walk.state();
        }
    }
    ASSERT_GT(legs, 100u);
    const double mean_leg_s = 0.1 * static_cast<double>(straight_ticks) / static_cast<double>(legs);
    EXPECT_NEAR(mean_leg_s, 4.0, 0.4);
    const double mean_turn_s = 0.1 * static_cast<double>(turn_ticks) / static_cast<double>(turns);
    EXPECT_NEAR(mean_turn_s, 0.4, 0.1); // uniform over [0, 0.8] s, zero-length turns do not show
}

TEST(RandomWalk, TurnsAwayFromAnObstacleOnTheFrontLeft)
{
    auto walk = make_walk();
    const auto w = walk.step(only(0, 0.5)); // 17°: front left
    EXPECT_EQ(walk.state(), RandomWalk::State::avoid);
    EXPECT_GT(w.left, 0.0);
    EXPECT_LT(w.right, 0.0);
}

TEST(RandomWalk, TurnsAwayFromAnObstacleOnTheFrontRight)
{
    auto walk = make_walk();
    const auto w = walk.step(only(7, 0.5)); // 343°: front right
    EXPECT_LT(w.left, 0.0);
    EXPECT_GT(w.right, 0.0);
}

TEST(RandomWalk, KeepsItsAvoidanceDirectionUntilClearThenStartsALeg)
{
    auto walk = make_walk();
    const auto first = walk.step(only(0, 0.5));
    const auto second = walk.step(only(7, 0.5)); // the obstacle seems to move across
    EXPECT_EQ(first, second);
    walk.step(Proximity{});
    EXPECT_EQ(walk.state(), RandomWalk::State::straight);
}

TEST(RandomWalk, IgnoresObstaclesBesideAndBehind)
{
    auto walk = make_walk();
    for (std::size_t s : {2u, 3u, 4u, 5u}) { // 90°, 150°, 210°, 270°
        walk.step(only(s, 0.9));
        EXPECT_NE(walk.state(), RandomWalk::State::avoid) << "sensor " << s;
    }
}

TEST(RandomWalk, ReadingsAtOrBelowTheThresholdDoNotTriggerAvoidance)
{
    auto walk = make_walk();
    walk.step(only(0, ScenarioConfig{}.random_walk.avoid_threshold));
    EXPECT_NE(walk.state(), RandomWalk::State::avoid);
}

TEST(Controller, IsAFunctionOfSeedAndRobotId)
{
    ScenarioConfig config;
    auto run = [&](RobotId id, std::uint64_t seed) {
        config.seed = seed;
        Controller c(config, id);
        std::vector<Actuation> out;
        for (int k = 0; k < 2000; ++k)
            out.push_back(c.step(SensorReadings{}, GlbsView{}).actuation);
        return out;
    };
    EXPECT_EQ(run(3, 1), run(3, 1));
    EXPECT_NE(run(3, 1), run(4, 1));
    EXPECT_NE(run(3, 1), run(3, 2));
}

TEST(Controller, ExploresInTheDetectFireBehaviour)
{
    Controller c(ScenarioConfig{}, 0);
    const auto a = c.step(SensorReadings{}, GlbsView{}).actuation;
    EXPECT_EQ(a.behaviour, Behaviour::detect_fire);
    EXPECT_FALSE(a.water);
    EXPECT_GT(a.left_speed + a.right_speed, 0.0);
}

} // namespace
} // namespace swarm::controller
