#include "world/core/world.hpp"
#include "world/io/link_script_file.hpp"

#include <gtest/gtest.h>

namespace swarm::world {
namespace {

ScenarioConfig four_robots()
{
    ScenarioConfig c;
    c.swarm.robots = 4;
    c.arena.area = 4.0;
    return c;
}

TEST(LinkScript, PhasesGroupRobotsWhateverTheirPositions)
{
    World w(four_robots());
    w.script_links(parse_link_script("0-1: 0 1 | 2 3\n2-: all\n", "s", 4));
    EXPECT_TRUE(w.links().linked(0, 1));
    EXPECT_TRUE(w.links().linked(2, 3));
    EXPECT_FALSE(w.links().linked(1, 2));
    const auto sensed = w.sense(0);
    ASSERT_EQ(sensed.neighbours.size(), 1u);
    EXPECT_EQ(sensed.neighbours[0].id, 1u);
    std::vector<Actuation> still(4);
    w.step(still);
    EXPECT_FALSE(w.links().linked(1, 2)) << "tick 1 is still in the first phase";
    w.step(still);
    EXPECT_TRUE(w.links().linked(1, 2)) << "from tick 2 all are linked";
}

TEST(LinkScript, DeadRobotsAndUnlistedRobotsHaveNoLinks)
{
    World w(four_robots());
    w.script_links(parse_link_script("0-: 0 1 2\n", "s", 4));
    EXPECT_TRUE(w.links().neighbours(3).empty());
    w.set_alive(1, false);
    EXPECT_FALSE(w.links().linked(0, 1));
    EXPECT_TRUE(w.links().linked(0, 2));
}

TEST(LinkScript, BadLinesNameTheFileAndLine)
{
    EXPECT_THROW(parse_link_script("0-9 0 1\n", "s", 4), FileError);
    try {
        parse_link_script("# ok\n0-9: 0 7\n", "links.txt", 4);
        FAIL();
    } catch (const FileError& e) {
        EXPECT_STREQ(e.what(), "links.txt:2: robot 7 does not exist (4 robots)");
    }
    EXPECT_THROW(parse_link_script("9-3: all\n", "s", 4), FileError);
    EXPECT_THROW(parse_link_script("x-: all\n", "s", 4), FileError);
}

} // namespace
} // namespace swarm::world
