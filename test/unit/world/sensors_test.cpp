#include "world/core/world.hpp"

#include "world/core/proximity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swarm::world {
namespace {

ScenarioConfig scene(int robots)
{
    ScenarioConfig config;
    config.swarm.robots = robots;
    return config;
}

double sensor_angle(const ScenarioConfig& config, std::size_t s)
{
    return deg_to_rad(config.robot.proximity_angles_deg[s]);
}

TEST(Proximity, EachSensorSeesAWallInItsDirection)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const double h = world.arena_half_side();
    const double r = config.robot.body_radius;
    const double gap = 0.04; // body surface to the +x wall
    for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
        // Turn the robot so that sensor s points straight at the +x wall.
        world.place(0, Pose{h - r - gap, 0.0, -sensor_angle(config, s)});
        const SensorReadings readings = world.sense(0);
        EXPECT_NEAR(readings.proximity[s], 1.0 - gap / config.robot.proximity_range, 1e-9) << "sensor " << s;
        // The sensor pointing most nearly away sees nothing.
        for (std::size_t o = 0; o < proximity_sensor_count; ++o) {
            const double relative = wrap_angle(sensor_angle(config, o) - sensor_angle(config, s));
            if (std::abs(relative) > deg_to_rad(120)) {
                EXPECT_EQ(readings.proximity[o], 0.0) << "sensor " << o << " while " << s << " faces the wall";
            }
        }
    }
}

TEST(Proximity, ObliqueWallDistanceIsMeasuredAlongTheRay)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const double h = world.arena_half_side();
    const double r = config.robot.body_radius;
    world.place(0, Pose{h - r - 0.03, 0.0, 0.0}); // facing the +x wall
    const SensorReadings readings = world.sense(0);
    const double a = sensor_angle(config, 0); // 17°
    const double along_ray = (h - (h - r - 0.03 + r * std::cos(a))) / std::cos(a);
    EXPECT_NEAR(readings.proximity[0], 1.0 - along_ray / config.robot.proximity_range, 1e-9);
    EXPECT_NEAR(readings.proximity[7], readings.proximity[0], 1e-9); // 343° mirrors 17°
}

TEST(Proximity, EachSensorSeesARobotInItsDirection)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    const double r = config.robot.body_radius;
    const double gap = 0.06; // surface to surface
    const double heading = 0.4;
    for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
        const double direction = heading + sensor_angle(config, s);
        world.place(0, Pose{0.0, 0.0, heading});
        world.place(1, Pose{(2 * r + gap) * std::cos(direction), (2 * r + gap) * std::sin(direction), 0.0});
        EXPECT_NEAR(world.sense(0).proximity[s], 1.0 - gap / config.robot.proximity_range, 1e-9) << "sensor " << s;
    }
}

TEST(Proximity, TouchingRobotReadsOne)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    world.place(0, Pose{0.0, 0.0, -sensor_angle(config, 2)}); // sensor 2 (90°) points along +x
    world.place(1, Pose{2 * config.robot.body_radius, 0.0, 0.0});
    EXPECT_NEAR(world.sense(0).proximity[2], 1.0, 1e-9);
}

TEST(Proximity, NothingWithinRangeReadsZero)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    const double r = config.robot.body_radius;
    for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
        const double direction = sensor_angle(config, s);
        const double d = 2 * r + config.robot.proximity_range + 0.005;
        world.place(0, Pose{0.0, 0.0, 0.0});
        world.place(1, Pose{d * std::cos(direction), d * std::sin(direction), 0.0});
        for (double reading : world.sense(0).proximity)
            EXPECT_EQ(reading, 0.0) << "robot beyond range of sensor " << s;
    }
}

TEST(Proximity, DeadRobotIsStillSeen)
{
    const ScenarioConfig config = scene(2);
    World world(config);
    world.place(0, Pose{0.0, 0.0, -sensor_angle(config, 0)});
    world.place(1, Pose{2 * config.robot.body_radius + 0.05, 0.0, 0.0});
    world.set_alive(1, false);
    EXPECT_NEAR(world.sense(0).proximity[0], 0.5, 1e-9);
}

TEST(Proximity, GridAgreesWithBruteForceInACrowd)
{
    ScenarioConfig config = scene(120);
    config.arena.area = 2.0;
    World world(config);
    const std::vector<Actuation> forward(120, Actuation{0.1, 0.09});
    for (int t = 0; t < 100; ++t)
        world.step(forward); // packs robots against the walls and each other

    std::vector<Pose> poses;
    std::vector<RobotId> everyone;
    for (RobotId i = 0; i < 120; ++i) {
        poses.push_back(world.pose(i));
        everyone.push_back(i);
    }
    const Arena arena{world.arena_half_side()};
    std::size_t seen = 0;
    for (RobotId i = 0; i < 120; ++i) {
        const auto expected = proximity_readings(i, poses, everyone, config.robot, arena);
        const auto actual = world.sense(i).proximity;
        for (std::size_t s = 0; s < proximity_sensor_count; ++s) {
            EXPECT_EQ(actual[s], expected[s]) << "robot " << i << " sensor " << s;
            seen += actual[s] > 0.0 ? 1 : 0;
        }
    }
    EXPECT_GT(seen, 100u);
}

TEST(Ground, ReadsBlackOverTheFireAndWhiteElsewhere)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const FirePatch& fire = world.fire();
    ASSERT_TRUE(fire.burning);

    world.place(0, Pose{fire.centre.x(), fire.centre.y(), 1.0});
    for (double g : world.sense(0).ground)
        EXPECT_EQ(g, 0.0);

    // The far corner of the arena from the fire is well away from it.
    const double h = world.arena_half_side();
    const double cx = fire.centre.x() > 0 ? -h + 0.1 : h - 0.1;
    const double cy = fire.centre.y() > 0 ? -h + 0.1 : h - 0.1;
    world.place(0, Pose{cx, cy, 0.0});
    for (double g : world.sense(0).ground)
        EXPECT_EQ(g, 1.0);
}

TEST(Ground, EachSensorReadsItsOwnSpot)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    const FirePatch& fire = world.fire();
    // Heading +x, sensors 3 cm ahead at y = −9, 0, +9 mm. Put the fire's lower edge between the
    // middle and the left sensor: only the left one (index 2) is over the patch.
    const double x = fire.centre.x() - 0.03;
    const double y = fire.centre.y() - fire.radius - 0.0045;
    world.place(0, Pose{x, y, 0.0});
    const auto ground = world.sense(0).ground;
    EXPECT_EQ(ground[0], 1.0);
    EXPECT_EQ(ground[1], 1.0);
    EXPECT_EQ(ground[2], 0.0);

    // Rotated by π the left sensor is the one at −y in the world: it now reads white.
    world.place(0, Pose{fire.centre.x() + 0.03, y, std::numbers::pi});
    const auto flipped = world.sense(0).ground;
    EXPECT_EQ(flipped[0], 0.0);
    EXPECT_EQ(flipped[1], 1.0);
    EXPECT_EQ(flipped[2], 1.0);
}

TEST(Sense, ReportsTickAndPose)
{
    const ScenarioConfig config = scene(1);
    World world(config);
    world.place(0, Pose{0.1, -0.2, 0.3});
    const std::vector<Actuation> still(1);
    world.step(still);
    world.step(still);
    const SensorReadings readings = world.sense(0);
    EXPECT_EQ(readings.tick, 2u);
    EXPECT_EQ(readings.pose, (Pose{0.1, -0.2, 0.3}));
    EXPECT_DOUBLE_EQ(world.sim_time(), 0.2);
}

} // namespace
} // namespace swarm::world
