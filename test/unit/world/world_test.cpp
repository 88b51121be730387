#include "world/core/world.hpp"

#include "common/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace swarm::world {
namespace {

ScenarioConfig scene(int robots, double area, std::uint64_t seed = 1)
{
    ScenarioConfig config;
    config.seed = seed;
    config.arena.area = area;
    config.swarm.robots = robots;
    return config;
}

std::vector<Pose> poses_of(const World& world)
{
    std::vector<Pose> poses;
    for (RobotId i = 0; i < world.robot_count(); ++i)
        poses.push_back(world.pose(i));
    return poses;
}

void expect_valid_placement(const ScenarioConfig& config)
{
    const World world(config);
    const double h = world.arena_half_side();
    const double r = config.robot.body_radius;
    const FirePatch& fire = world.fire();
    ASSERT_EQ(world.robot_count(), static_cast<std::size_t>(config.swarm.robots));
    EXPECT_NEAR(h, std::sqrt(config.arena.area) / 2, 1e-15);
    EXPECT_DOUBLE_EQ(fire.radius, config.fire.diameter / 2);
    EXPECT_TRUE(fire.burning);
    EXPECT_LE(std::abs(fire.centre.x()) + fire.radius, h);
    EXPECT_LE(std::abs(fire.centre.y()) + fire.radius, h);
    for (RobotId i = 0; i < world.robot_count(); ++i) {
        const Pose& p = world.pose(i);
        EXPECT_LE(std::abs(p.x) + r, h);
        EXPECT_LE(std::abs(p.y) + r, h);
        EXPECT_GE(p.theta, -std::numbers::pi);
        EXPECT_LT(p.theta, std::numbers::pi);
        EXPECT_GE((p.position() - fire.centre).norm(), fire.radius + r) << "robot " << i << " starts on the fire";
        for (RobotId j = i + 1; j < world.robot_count(); ++j)
            EXPECT_GE((p.position() - world.pose(j).position()).norm(), 2 * r) << i << "–" << j;
    }
}

TEST(Placement, RobotsInsideApartAndOffTheFire)
{
    expect_valid_placement(scene(21, 7.0));
    expect_valid_placement(scene(42, 7.0, 99));
    expect_valid_placement(scene(168, 28.0, 5));
    expect_valid_placement(scene(80, 1.0, 3)); // crowded
}

TEST(Placement, TicksStartAtZero)
{
    const World world(scene(21, 7.0));
    EXPECT_EQ(world.tick(), 0u);
    EXPECT_EQ(world.sim_time(), 0.0);
    EXPECT_EQ(world.links().size(), 21u);
}

TEST(Placement, SameSeedSamePosesOtherSeedOther)
{
    const World a(scene(21, 7.0, 42));
    const World b(scene(21, 7.0, 42));
    const World c(scene(21, 7.0, 43));
    EXPECT_EQ(poses_of(a), poses_of(b));
    EXPECT_EQ(a.fire().centre, b.fire().centre);
    EXPECT_EQ(a.links(), b.links());
    EXPECT_NE(poses_of(a), poses_of(c));
    EXPECT_NE(a.fire().centre, c.fire().centre);
}

TEST(Placement, TooManyRobotsThrows) { EXPECT_THROW(World(scene(1000, 1.0)), std::invalid_argument); }

TEST(Placement, FireLargerThanTheArenaThrows)
{
    ScenarioConfig config = scene(1, 0.25);
    config.fire.diameter = 0.6;
    EXPECT_THROW(World{config}, std::invalid_argument);
}

TEST(Placement, ZeroRobotsIsAnEmptyWorld)
{
    World world(scene(0, 7.0));
    EXPECT_EQ(world.robot_count(), 0u);
    world.step({});
    EXPECT_EQ(world.tick(), 1u);
}

TEST(Step, DeadRobotStopsMoving)
{
    World world(scene(2, 7.0));
    world.place(0, Pose{0.0, 0.0, 0.0});
    world.place(1, Pose{0.0, 0.5, 0.0});
    world.set_alive(0, false);
    const std::vector<Actuation> forward(2, Actuation{0.1, 0.1});
    world.step(forward);
    EXPECT_EQ(world.pose(0), (Pose{0.0, 0.0, 0.0}));
    EXPECT_NEAR(world.pose(1).x, 0.01, 1e-15);
}

TEST(Step, MissingActuationMeansStandStillExtraIsIgnored)
{
    World world(scene(2, 7.0));
    world.place(0, Pose{0.0, 0.0, 0.0});
    world.place(1, Pose{0.0, 0.5, 0.0});
    const std::vector<Actuation> one{Actuation{0.1, 0.1}};
    world.step(one);
    EXPECT_NEAR(world.pose(0).x, 0.01, 1e-15);
    EXPECT_EQ(world.pose(1), (Pose{0.0, 0.5, 0.0}));

    const std::vector<Actuation> three(3, Actuation{0.1, 0.1});
    world.step(three);
    EXPECT_NEAR(world.pose(1).x, 0.01, 1e-15);
    EXPECT_EQ(world.tick(), 2u);
}

TEST(Step, WaterAwayFromThePatchLeavesTheFireBurning)
{
    World world(scene(21, 7.0));
    std::vector<RobotId> on_patch;
    for (RobotId id = 0; id < world.robot_count(); ++id)
        if (world.at_patch(id))
            on_patch.push_back(id);
    ASSERT_LT(on_patch.size(), static_cast<std::size_t>(scene(21, 7.0).glbs.r_est))
        << "fewer than glbs.r_est start on the patch";
    const std::vector<Actuation> water(21, Actuation{0.0, 0.0, true});
    world.step(water);
    ASSERT_TRUE(world.last_water()) << "every robot turned its water on";
    EXPECT_EQ(world.last_water()->started.size(), 21u);
    EXPECT_EQ(world.last_water()->at_patch, on_patch);
    EXPECT_FALSE(world.last_water()->put_out);
    EXPECT_TRUE(world.fire().burning);
}

std::vector<Actuation> random_actuation(Rng& rng, std::size_t n)
{
    std::vector<Actuation> actuation(n);
    for (auto& a : actuation)
        a = Actuation{rng.uniform(-0.13, 0.13), rng.uniform(-0.13, 0.13)};
    return actuation;
}

TEST(Determinism, SameActuationSameWorld)
{
    const ScenarioConfig config = scene(42, 7.0, 11);
    World a(config);
    World b(config);
    Rng rng_a(3);
    Rng rng_b(3);
    for (int t = 0; t < 500; ++t) {
        a.step(random_actuation(rng_a, 42));
        b.step(random_actuation(rng_b, 42));
    }
    EXPECT_EQ(poses_of(a), poses_of(b));
    EXPECT_EQ(a.links(), b.links());
    for (RobotId i = 0; i < 42; ++i)
        EXPECT_EQ(a.sense(i), b.sense(i));
}

} // namespace
} // namespace swarm::world
