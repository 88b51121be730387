#include "world/core/link_mask.hpp"

#include "world/core/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace swarm::world {
namespace {

using Ids = std::vector<RobotId>;

ScenarioConfig scene(int robots)
{
    ScenarioConfig config;
    config.swarm.robots = robots;
    return config;
}

TEST(LinkMask, LinksAreSymmetricSortedAndUnique)
{
    LinkMask mask(4);
    mask.link(2, 0);
    mask.link(2, 3);
    mask.link(1, 2);
    mask.link(0, 2);
    mask.link(1, 1); // self links are ignored
    EXPECT_EQ(mask.neighbours(2), (Ids{0, 1, 3}));
    EXPECT_EQ(mask.neighbours(0), (Ids{2}));
    EXPECT_EQ(mask.neighbours(1), (Ids{2}));
    EXPECT_TRUE(mask.linked(3, 2));
    EXPECT_FALSE(mask.linked(0, 1));
    EXPECT_FALSE(mask.linked(1, 1));
    EXPECT_FALSE(mask.linked(9, 0));
}

TEST(Links, WithinRangeLinkedBeyondNot)
{
    const ScenarioConfig config = scene(3);
    World world(config);
    world.place(0, Pose{0.0, 0.0, 0.0});
    world.place(1, Pose{0.0, config.comm.range - 1e-6, 0.0});
    world.place(2, Pose{0.0, -(config.comm.range + 1e-6), 0.0});
    const LinkMask& links = world.links();
    EXPECT_TRUE(links.linked(0, 1));
    EXPECT_TRUE(links.linked(1, 0));
    EXPECT_FALSE(links.linked(0, 2));
    EXPECT_FALSE(links.linked(1, 2));
    EXPECT_EQ(links.neighbours(0), (Ids{1}));
    EXPECT_EQ(links.neighbours(2), Ids{});
}

TEST(Links, ThirdBodyBlocksTheLineOfSight)
{
    ScenarioConfig config = scene(3);
    World world(config);
    world.place(0, Pose{0.0, 0.0, 0.0});
    world.place(1, Pose{0.3, 0.0, 0.0});
    world.place(2, Pose{0.15, 0.02, 0.0}); // its disc crosses the 0–1 segment
    EXPECT_FALSE(world.links().linked(0, 1));
    EXPECT_TRUE(world.links().linked(0, 2));
    EXPECT_TRUE(world.links().linked(1, 2));

    world.place(2, Pose{0.15, 0.04, 0.0}); // now it clears the segment (4 cm > 3.5 cm)
    EXPECT_TRUE(world.links().linked(0, 1));

    config.comm.line_of_sight = false;
    World open(config);
    open.place(0, Pose{0.0, 0.0, 0.0});
    open.place(1, Pose{0.3, 0.0, 0.0});
    open.place(2, Pose{0.15, 0.02, 0.0});
    EXPECT_TRUE(open.links().linked(0, 1));
}

TEST(Links, DeadRobotLosesItsLinksButStillBlocks)
{
    const ScenarioConfig config = scene(3);
    World world(config);
    world.place(0, Pose{0.0, 0.0, 0.0});
    world.place(1, Pose{0.3, 0.0, 0.0});
    world.place(2, Pose{0.15, 0.0, 0.0});
    world.set_alive(2, false);
    EXPECT_FALSE(world.alive(2));
    EXPECT_EQ(world.links().neighbours(2), Ids{});
    EXPECT_FALSE(world.links().linked(0, 2));
    EXPECT_FALSE(world.links().linked(0, 1)); // the dead body is in the way
    EXPECT_TRUE(world.sense(0).neighbours.empty());

    world.set_alive(2, true);
    EXPECT_TRUE(world.links().linked(0, 2));
}

TEST(Links, RecomputedAfterEveryStep)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    world.place(0, Pose{0.0, 0.0, std::numbers::pi});
    world.place(1, Pose{config.comm.range - 0.005, 0.0, 0.0});
    ASSERT_TRUE(world.links().linked(0, 1));
    const std::vector<Actuation> apart(2, Actuation{0.1, 0.1});
    world.step(apart);
    EXPECT_FALSE(world.links().linked(0, 1));
}

TEST(Links, MaskIsSymmetricInACrowd)
{
    ScenarioConfig config = scene(168);
    config.arena.area = 28.0;
    World world(config);
    const LinkMask& links = world.links();
    ASSERT_EQ(links.size(), 168u);
    std::size_t total = 0;
    for (RobotId i = 0; i < 168; ++i) {
        const Ids& n = links.neighbours(i);
        EXPECT_TRUE(std::is_sorted(n.begin(), n.end()));
        for (RobotId j : n) {
            EXPECT_TRUE(links.linked(j, i));
            EXPECT_LE((world.pose(i).position() - world.pose(j).position()).norm(), config.comm.range);
        }
        total += n.size();
    }
    EXPECT_GT(total, 0u);
}

TEST(Links, GridAgreesWithBruteForce)
{
    // The world finds candidates through a spatial grid; check it against all pairs and all
    // third bodies in a crowded arena, after the swarm has moved a while.
    ScenarioConfig config = scene(120);
    config.arena.area = 4.0;
    World world(config);
    std::vector<Actuation> actuation(120);
    for (RobotId i = 0; i < 120; ++i)
        actuation[i] = Actuation{0.1, 0.1 - 0.001 * (i % 7)};
    for (int t = 0; t < 50; ++t)
        world.step(actuation);
    world.set_alive(7, false);

    const double r = config.robot.body_radius;
    for (RobotId i = 0; i < 120; ++i) {
        for (RobotId j = 0; j < 120; ++j) {
            if (i == j)
                continue;
            const Vec2 a = world.pose(i).position();
            const Vec2 b = world.pose(j).position();
            bool expected = world.alive(i) && world.alive(j) && (a - b).norm() <= config.comm.range;
            for (RobotId k = 0; k < 120 && expected; ++k) {
                if (k == i || k == j)
                    continue;
                const Vec2 c = world.pose(k).position();
                const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                if ((a + t * (b - a) - c).norm() < r)
                    expected = false;
            }
            EXPECT_EQ(world.links().linked(i, j), expected) << i << "–" << j;
        }
    }
}

TEST(RangeAndBearing, ReportsLinkedNeighboursInTheReceiversFrame)
{
    const ScenarioConfig config = scene(4);
    World world(config);
    world.place(0, Pose{0.0, 0.0, std::numbers::pi / 2}); // facing +y
    world.place(1, Pose{0.2, 0.0, 0.0});                  // on its right
    world.place(2, Pose{-0.1, -0.1, 0.0});                // behind, to the left
    world.place(3, Pose{0.0, -0.25, 0.0});                // straight behind: bearing −π
    const SensorReadings readings = world.sense(0);
    ASSERT_EQ(readings.neighbours.size(), 3u);
    EXPECT_EQ(readings.neighbours[0].id, 1u);
    EXPECT_EQ(readings.neighbours[1].id, 2u);
    EXPECT_EQ(readings.neighbours[2].id, 3u);
    EXPECT_NEAR(readings.neighbours[0].range, 0.2, 1e-12);
    EXPECT_NEAR(readings.neighbours[0].bearing, -std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(readings.neighbours[1].range, std::sqrt(0.02), 1e-12);
    EXPECT_NEAR(readings.neighbours[1].bearing, 3 * std::numbers::pi / 4, 1e-12);
    EXPECT_NEAR(readings.neighbours[2].range, 0.25, 1e-12);
    EXPECT_DOUBLE_EQ(readings.neighbours[2].bearing, -std::numbers::pi); // wrapped into [−π, π)

    // Seen from robot 1 (facing +x), robot 0 is straight behind, too.
    const SensorReadings from_one = world.sense(1);
    ASSERT_FALSE(from_one.neighbours.empty());
    EXPECT_EQ(from_one.neighbours[0].id, 0u);
    EXPECT_DOUBLE_EQ(from_one.neighbours[0].bearing, -std::numbers::pi);
}

TEST(RangeAndBearing, NeighboursAreExactlyTheLinks)
{
    ScenarioConfig config = scene(42);
    config.arena.area = 7.0;
    World world(config);
    for (RobotId i = 0; i < 42; ++i) {
        Ids ids;
        for (const RabReading& n : world.sense(i).neighbours)
            ids.push_back(n.id);
        EXPECT_EQ(ids, world.links().neighbours(i));
    }
}

} // namespace
} // namespace swarm::world
