#include "world/core/world.hpp"

#include <gtest/gtest.h>

namespace swarm::world {
namespace {

class Fire : public ::testing::Test {
protected:
    Fire()
    {
        config.swarm.robots = 6;
        config.arena.area = 7.0;
        world.emplace(config);
        // Robots 0..4 on the patch (apart from one another), 5 far away.
        const auto c = world->fire().centre;
        for (RobotId id = 0; id < 5; ++id)
            world->place(id, Pose{c.x() - 0.2 + 0.1 * id, c.y(), 0.0});
        world->place(5, Pose{c.x() > 0 ? -1.0 : 1.0, c.y() > 0 ? -1.0 : 1.0, 0.0});
    }
    std::vector<Actuation> water(std::initializer_list<RobotId> on)
    {
        std::vector<Actuation> a(6);
        for (auto id : on)
            a[id].water = true;
        return a;
    }
    ScenarioConfig config;
    std::optional<World> world;
};

TEST_F(Fire, RobotsOnThePatchAreAtThePatch)
{
    for (RobotId id = 0; id < 5; ++id)
        EXPECT_TRUE(world->at_patch(id));
    EXPECT_FALSE(world->at_patch(5));
}

TEST_F(Fire, RestRobotsAtThePatchShootingInTheSameTickPutItOut)
{
    world->step(water({0, 1, 2, 3}));
    ASSERT_TRUE(world->last_water());
    EXPECT_TRUE(world->last_water()->put_out);
    EXPECT_EQ(world->last_water()->tick, 0u);
    EXPECT_FALSE(world->fire().burning);
    EXPECT_EQ(world->sense(0).ground, (std::array<double, 3>{1.0, 1.0, 1.0})) << "the patch turns white";
}

TEST_F(Fire, FewerThanRestOrNotInTheSameTickDoesNot)
{
    world->step(water({0, 1, 2}));
    EXPECT_FALSE(world->last_water()->put_out);
    world->step(water({0, 1, 2, 3})); // 3 keeps shooting, only 3 starts now
    EXPECT_EQ(world->last_water()->started, std::vector<RobotId>{3});
    EXPECT_FALSE(world->last_water()->put_out);
    EXPECT_TRUE(world->fire().burning);
}

TEST_F(Fire, WithAShotWindowShotsStartedWithinItOfOneAnotherPutItOut)
{
    config.fire.shot_window = 0.2; // two ticks
    world.emplace(config);
    const auto c = world->fire().centre;
    for (RobotId id = 0; id < 5; ++id)
        world->place(id, Pose{c.x() - 0.2 + 0.1 * id, c.y(), 0.0});
    world->step(water({0, 1}));
    world->step(water({0, 1}));
    world->step(water({0, 1, 2}));
    EXPECT_FALSE(world->last_water()->put_out) << "three so far";
    world->step(water({0, 1, 2, 3})); // 3 ticks after 0 and 1: they are out of the window
    EXPECT_FALSE(world->last_water()->put_out);
    world->step(water({0, 1, 2, 3, 4})); // 2, 3 and 4 within two ticks: still three
    EXPECT_FALSE(world->last_water()->put_out);
    EXPECT_TRUE(world->fire().burning);

    world.emplace(config);
    for (RobotId id = 0; id < 5; ++id)
        world->place(id, Pose{c.x() - 0.2 + 0.1 * id, c.y(), 0.0});
    world->step(water({0, 1}));
    world->step(water({0, 1, 2}));
    world->step(water({0, 1, 2, 3})); // 0 and 1 started two ticks before: within the window
    ASSERT_TRUE(world->last_water()->put_out);
    EXPECT_EQ(world->last_water()->shooters, (std::vector<RobotId>{0, 1, 2, 3}));
    EXPECT_EQ(world->last_water()->at_patch, std::vector<RobotId>{3});
}

TEST_F(Fire, ShootersAwayFromThePatchDoNotCount)
{
    world->step(water({0, 1, 2, 5}));
    EXPECT_EQ(world->last_water()->at_patch, (std::vector<RobotId>{0, 1, 2}));
    EXPECT_TRUE(world->fire().burning);
    world->step(water({}));
    EXPECT_FALSE(world->last_water()) << "no water turned on in that tick";
}

} // namespace
} // namespace swarm::world
