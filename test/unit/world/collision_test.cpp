#include "world/core/collision.hpp"

#include "common/rng.hpp"
#include "world/core/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace swarm::world {
namespace {

ScenarioConfig scene(int robots)
{
    ScenarioConfig config;
    config.swarm.robots = robots;
    return config;
}

double distance(const World& world, RobotId a, RobotId b)
{
    return (world.pose(a).position() - world.pose(b).position()).norm();
}

TEST(Collision, FreeTranslationStopsAtContactWithABody)
{
    const Arena arena{1.0};
    const std::vector<Pose> poses{Pose{0, 0, 0}, Pose{0.1, 0, 0}};
    const std::vector<RobotId> nearby{0, 1};
    const Obstacles obstacles{arena, poses, nearby, 0, 0.035};
    const Vec2 reached = free_translation(Vec2{0, 0}, Vec2{0.05, 0}, obstacles);
    EXPECT_LE(reached.x(), 0.03);
    EXPECT_GT(reached.x(), 0.03 - 1e-9);
    EXPECT_TRUE(obstacles.is_free(reached));
}

TEST(Collision, FreeTranslationStopsAtAWall)
{
    const Arena arena{1.0};
    const std::vector<Pose> poses{Pose{0.9, 0, 0}};
    const std::vector<RobotId> nearby{0};
    const Obstacles obstacles{arena, poses, nearby, 0, 0.035};
    EXPECT_FALSE(obstacles.is_free(Vec2{0.97, 0.0}));
    EXPECT_TRUE(obstacles.is_free(Vec2{0.965, 0.0}));
    const Vec2 reached = free_translation(Vec2{0.9, 0.0}, Vec2{1.0, 0.0}, obstacles);
    EXPECT_LE(reached.x(), 0.965);
    EXPECT_GT(reached.x(), 0.965 - 1e-9);
}

TEST(Collision, FreeTranslationKeepsAFreeTarget)
{
    const Arena arena{1.0};
    const std::vector<Pose> poses{Pose{0, 0, 0}};
    const std::vector<RobotId> nearby{0};
    const Obstacles obstacles{arena, poses, nearby, 0, 0.035};
    EXPECT_EQ(free_translation(Vec2{0, 0}, Vec2{0.05, 0.01}, obstacles), Vec2(0.05, 0.01));
}

TEST(Collision, HeadOnRobotsNeverOverlapAndStopAtContact)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    world.place(0, Pose{-0.2, 0.0, 0.0});
    world.place(1, Pose{0.2, 0.0, std::numbers::pi});
    const std::vector<Actuation> forward(2, Actuation{0.1, 0.1});
    const double contact = 2.0 * config.robot.body_radius;
    for (int t = 0; t < 100; ++t) {
        world.step(forward);
        ASSERT_GE(distance(world, 0, 1), contact - 1e-9) << "tick " << world.tick();
    }
    EXPECT_NEAR(distance(world, 0, 1), contact, 1e-6);
    EXPECT_NEAR(world.pose(0).y, 0.0, 1e-12);
    // Robot 0 moves first (id order), so they meet within one tick's travel of the middle.
    EXPECT_NEAR(world.pose(0).x + world.pose(1).x, 0.0, 0.01 + 1e-9);
}

TEST(Collision, RobotDrivenIntoAWallStaysInside)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const double h = world.arena_half_side();
    const double r = config.robot.body_radius;
    world.place(0, Pose{0.0, 0.0, 0.3}); // oblique, so it meets the +x wall off-axis
    const std::vector<Actuation> forward{Actuation{0.1, 0.1}};
    for (int t = 0; t < 2000; ++t) {
        world.step(forward);
        const Pose& p = world.pose(0);
        ASSERT_LE(std::abs(p.x) + r, h) << "tick " << world.tick();
        ASSERT_LE(std::abs(p.y) + r, h) << "tick " << world.tick();
    }
    EXPECT_NEAR(world.pose(0).x + r, h, 1e-6);
}

TEST(Collision, TurningIsNotBlockedByContact)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const double h = world.arena_half_side();
    world.place(0, Pose{h - config.robot.body_radius, 0.0, 0.0}); // touching the +x wall
    const std::vector<Actuation> spin{Actuation{-0.05, 0.05}};
    world.step(spin);
    EXPECT_NEAR(world.pose(0).theta, 0.1 / config.robot.wheel_base * config.clock.tick, 1e-12);
    EXPECT_EQ(world.pose(0).x, h - config.robot.body_radius);
}

TEST(Collision, DeadRobotDoesNotMoveButBlocks)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    world.place(0, Pose{-0.2, 0.0, 0.0});
    world.place(1, Pose{0.2, 0.0, std::numbers::pi});
    world.set_alive(1, false);
    const std::vector<Actuation> forward(2, Actuation{0.1, 0.1});
    for (int t = 0; t < 100; ++t)
        world.step(forward);
    EXPECT_EQ(world.pose(1).position(), Vec2(0.2, 0.0));
    EXPECT_NEAR(world.pose(0).x, 0.2 - 2.0 * config.robot.body_radius, 1e-6);
    EXPECT_GE(distance(world, 0, 1), 2.0 * config.robot.body_radius - 1e-9);
}

TEST(Collision, CrowdedRandomRunNeverOverlapsOrLeaves)
{
    ScenarioConfig config = scene(50);
    config.arena.area = 1.0;
    World world(config);
    const double h = world.arena_half_side();
    const double r = config.robot.body_radius;
    Rng rng(7);
    std::vector<Actuation> actuation(50);
    for (int t = 0; t < 2000; ++t) {
        // Commands beyond the motor limit on purpose: the world clamps them.
        for (auto& a : actuation)
            a = Actuation{rng.uniform(-0.05, 0.2), rng.uniform(-0.05, 0.2)};
        world.step(actuation);
        for (RobotId i = 0; i < 50; ++i) {
            const Pose& p = world.pose(i);
            ASSERT_LE(std::abs(p.x) + r, h) << "robot " << i << " tick " << world.tick();
            ASSERT_LE(std::abs(p.y) + r, h) << "robot " << i << " tick " << world.tick();
            for (RobotId j = i + 1; j < 50; ++j)
                ASSERT_GE(distance(world, i, j), 2.0 * r - 1e-9) << i << "–" << j << " tick " << world.tick();
        }
    }
}

} // namespace
} // namespace swarm::world
