// The placement functions return a reason instead of throwing; the World constructor turns that
// reason into its std::invalid_argument.
#include "world/core/placement.hpp"
#include "world/core/world.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swarm::world {
namespace {

TEST(PlacementResult, AFireLargerThanTheArenaIsNotPlacedAndSaysWhyWithoutDrawing)
{
    Rng rng(7), untouched(7);
    const auto fire = place_fire(Arena{0.125}, 0.6, rng);
    ASSERT_FALSE(fire);
    EXPECT_EQ(fire.reason(), "fire patch of diameter 0.600000 m does not fit in an arena of side 0.250000 m");
    EXPECT_EQ(rng.next_u64(), untouched.next_u64());
}

TEST(PlacementResult, AFireThatFitsIsPlacedInsideTheArena)
{
    Rng rng(7);
    const auto fire = place_fire(Arena{1.0}, 0.6, rng);
    ASSERT_TRUE(fire);
    EXPECT_DOUBLE_EQ(fire.value().radius, 0.3);
    EXPECT_TRUE(Arena{1.0}.contains_disc(fire.value().centre, fire.value().radius));
}

TEST(PlacementResult, ANegativeCountOrABodyLargerThanTheArenaIsNotPlacedAndSaysWhy)
{
    Rng rng(1);
    const FirePatch fire{};
    const auto negative = place_robots(-1, Arena{1.0}, 0.035, fire, rng);
    ASSERT_FALSE(negative);
    EXPECT_EQ(negative.reason(), "swarm.robots must not be negative, got -1");
    const auto too_big = place_robots(1, Arena{0.01}, 0.035, fire, rng);
    ASSERT_FALSE(too_big);
    EXPECT_EQ(too_big.reason(), "a robot of radius 0.035000 m does not fit in an arena of side 0.020000 m");
}

TEST(PlacementResult, TooManyRobotsAreNotPlacedAndTheReasonNamesWhatToChange)
{
    Rng rng(1);
    const auto poses = place_robots(1000, Arena{0.5}, 0.035, FirePatch{}, rng);
    ASSERT_FALSE(poses);
    EXPECT_NE(poses.reason().find("cannot place robot "), std::string::npos) << poses.reason();
    EXPECT_NE(poses.reason().find(" of 1000 without overlap in an arena of 1.000000 m² after 10000 attempts: "
                                  "lower swarm.robots or enlarge arena.area"),
              std::string::npos)
        << poses.reason();
}

TEST(PlacementResult, TheWorldRefusesAnImpossibleLayoutWithThePlacementReason)
{
    ScenarioConfig config;
    config.arena.area = 1.0;
    config.swarm.robots = 1000;
    const Arena arena{0.5 * config.arena.side()};
    Rng fire_rng(config.seed, rng_stream::fire);
    const FirePatch fire = place_fire(arena, config.fire.diameter, fire_rng).value();
    Rng placement_rng(config.seed, rng_stream::placement);
    const auto expected = place_robots(config.swarm.robots, arena, config.robot.body_radius, fire, placement_rng);
    ASSERT_FALSE(expected);
    try {
        const World world(config);
        FAIL() << "placed " << world.robot_count() << " robots";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(e.what(), expected.reason());
    }
}

} // namespace
} // namespace swarm::world
