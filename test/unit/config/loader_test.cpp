#include "config/doubts.hpp"
#include "config/loader.hpp"
#include "test/unit/config/print_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace swarm {
namespace {

const std::string default_yaml = std::string(SWARM_SOURCE_DIR) + "/config/default.yaml";

/// The message of the ConfigError that loading `text` as "x.yaml" throws ("" if none).
std::string error_of(const std::string& text, const std::vector<ConfigOverride>& overrides = {})
{
    try {
        load_config_text(text, "x.yaml", overrides);
    } catch (const ConfigError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
        return msg;
    }
    ADD_FAILURE() << "no ConfigError for:\n" << text;
    return {};
}

std::string error_of_set(const std::string& argument, const std::string& text = "")
{
    return error_of(text, {parse_override(argument)});
}

#define EXPECT_STARTS_WITH(msg, prefix) EXPECT_EQ((msg).rfind((prefix), 0), 0u) << (msg)
#define EXPECT_CONTAINS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

// ---- loading ------------------------------------------------------------------------------------

TEST(Loader, DefaultYamlEqualsStructDefaultsWith21Robots)
{
    const ScenarioConfig c = load_config(default_yaml);
    EXPECT_EQ(c, ScenarioConfig{});
    EXPECT_EQ(c.swarm.robots, 21);
    EXPECT_EQ(c.seed, 1u);
    EXPECT_EQ(c.arena.area, 7.0);
    EXPECT_EQ(c.swarm.density, 3.0);
}

TEST(Loader, AreaOverrideOnDefaultYamlGives42Robots)
{
    const ScenarioConfig c = load_config(default_yaml, {parse_override("arena.area=14")});
    EXPECT_EQ(c.arena.area, 14.0);
    EXPECT_EQ(c.swarm.robots, 42);
}

TEST(Loader, RobotsAreRoundedAreaTimesDensity)
{
    EXPECT_EQ(load_config_text("arena: {area: 28}\nswarm: {density: 6}\n", "x.yaml").swarm.robots, 168);
    EXPECT_EQ(load_config_text("swarm: {density: 1.5}\n", "x.yaml").swarm.robots, 11); // 10.5 → 11
    EXPECT_EQ(load_config_text("swarm: {density: 1.4}\n", "x.yaml").swarm.robots, 10); // 9.8 → 10
}

TEST(Doubts, ASwarmTooSmallForRAsyncOrExactlyItIsSaidTheDefaultIsNot)
{
    ScenarioConfig c;
    EXPECT_TRUE(glbs_doubts(c).empty()) << "21 robots, |R_async| 7";
    c.swarm.robots = 5;
    ASSERT_EQ(glbs_doubts(c).size(), 1u);
    EXPECT_NE(glbs_doubts(c)[0].find("5 robots cannot switch: |R_async| = glbs.r_est + glbs.delta_r_sync + "
                                     "glbs.delta_r_async = 7"),
              std::string::npos);
    c.swarm.robots = 7;
    ASSERT_EQ(glbs_doubts(c).size(), 1u);
    EXPECT_NE(glbs_doubts(c)[0].find("exactly |R_async|"), std::string::npos);
    c.glbs.delta_r_async = 0; // |R_async| 6 of 7 robots
    EXPECT_TRUE(glbs_doubts(c).empty());
}

TEST(Loader, ExplicitRobotsWinOverDensity)
{
    EXPECT_EQ(load_config_text("swarm:\n  density: 3\n  robots: 10\n", "x.yaml").swarm.robots, 10);
    EXPECT_EQ(load_config_text("swarm:\n  robots: 10\n", "x.yaml", {parse_override("swarm.robots=12")}).swarm.robots,
              12);
    EXPECT_EQ(
        load_config(default_yaml, {parse_override("swarm.robots=9"), parse_override("arena.area=14")}).swarm.robots, 9);
}

TEST(Loader, MissingKeysKeepDefaults)
{
    EXPECT_EQ(load_config_text("", "empty.yaml"), ScenarioConfig{});
    EXPECT_EQ(load_config_text("# nothing\narena:\n", "x.yaml"), ScenarioConfig{});

    const ScenarioConfig c = load_config_text("seed: 7\nclock:\n  mode: realtime\ncomm:\n  line_of_sight: false\n"
                                              "glbs: {imposed_delay: 2.5}\n",
                                              "x.yaml");
    ScenarioConfig expected;
    expected.seed = 7;
    expected.clock.mode = ClockMode::realtime;
    expected.comm.line_of_sight = false;
    expected.glbs.imposed_delay = 2.5;
    EXPECT_EQ(c, expected);
}

TEST(Loader, SequencesAreRead)
{
    const ScenarioConfig c = load_config_text("robot:\n  proximity_angles_deg: [0, 45, 90, 135, 180, 225, 270, 315.5]\n"
                                              "  ground_sensors:\n    - [0.02, -0.01]\n    - [0.02, 0]\n"
                                              "    - [0.02, 0.01]\n",
                                              "x.yaml");
    EXPECT_EQ(c.robot.proximity_angles_deg[7], 315.5);
    EXPECT_EQ(c.robot.ground_sensors[0].y(), -0.01);
    EXPECT_EQ(c.robot.ground_sensors[2].x(), 0.02);
}

// ---- errors: unknown keys, types, ranges --------------------------------------------------------

TEST(LoaderErrors, UnknownKeyNamesFileLineAndPath)
{
    const std::string msg = error_of("seed: 1\narena:\n  aera: 7\n");
    EXPECT_STARTS_WITH(msg, "x.yaml:3: arena.aera: unknown key");
    EXPECT_CONTAINS(msg, "area"); // the allowed keys

    const std::string top = error_of("seed: 1\n\nfires:\n  diameter: 1\n");
    EXPECT_STARTS_WITH(top, "x.yaml:3: fires: unknown key");
    EXPECT_CONTAINS(top, "fire");
}

TEST(LoaderErrors, ASecondDocumentIsRefusedAtItsLine)
{
    EXPECT_EQ(error_of("seed: 1\n---\nseed: 2\n"),
              "x.yaml:2: (top level): expected one YAML document, a second one starts here");
}

// test/fuzz/corpus/config_loader/regression-stray-comma: yaml-cpp 0.7's LoadAll never returned
// on a ',' outside a flow collection (it made empty documents until memory ran out).
TEST(LoaderErrors, AStrayCommaIsRefusedAtItsLineInsteadOfExhaustingMemory)
{
    EXPECT_EQ(error_of(",z"), "x.yaml:1: (top level): expected one YAML document, a second one starts here");
    EXPECT_EQ(error_of("[a],"), "x.yaml:1: (top level): expected one YAML document, a second one starts here");
    EXPECT_EQ(error_of("{seed: 1}\n\n,\n"),
              "x.yaml:3: (top level): expected one YAML document, a second one starts here");
}

// test/fuzz/corpus/config_loader/regression-empty-key: the message named an empty path.
TEST(LoaderErrors, AnEmptyKeyIsNoPlainName)
{
    EXPECT_EQ(error_of("'': 1\n"), "x.yaml:1: (top level): keys must be plain names, got the string ''");
    EXPECT_EQ(error_of("arena:\n  '': 1\n"), "x.yaml:2: arena: keys must be plain names, got the string ''");
    EXPECT_STARTS_WITH(error_of("!:: :"), "x.yaml:1: (top level): keys must be plain names, got ");
}

// test/fuzz/corpus/config_loader/regression-default-ground-sensors: a smaller body with the default
// ground sensors was accepted, and its own snapshot refused.
TEST(LoaderErrors, TheDefaultGroundSensorsMustLieUnderASmallerBody)
{
    EXPECT_EQ(error_of("seed: 1\nrobot:\n  body_radius: 0.03\n  wheel_base: 0.05\n"),
              "x.yaml:3: robot.ground_sensors[0]: must lie under the body: distance 0.0313209 m from the centre "
              "exceeds robot.body_radius 0.03 m");
    EXPECT_NO_THROW(load_config_text("robot:\n  body_radius: 0.0314\n  wheel_base: 0.05\n", "x.yaml"));
}

TEST(LoaderErrors, DuplicateKey)
{
    EXPECT_STARTS_WITH(error_of("arena:\n  area: 7\n  area: 14\n"), "x.yaml:3: arena.area: duplicate key");
}

TEST(LoaderErrors, WrongTypeNamesLine)
{
    EXPECT_EQ(error_of("seed: 1\narena:\n  area: abc\n"), "x.yaml:3: arena.area: expected a number, got 'abc'");
    EXPECT_STARTS_WITH(error_of("arena:\n  area: '7'\n"), "x.yaml:2: arena.area: expected a number");
    EXPECT_STARTS_WITH(error_of("arena:\n  area: [7]\n"), "x.yaml:2: arena.area: expected a number, got a sequence");
    EXPECT_STARTS_WITH(error_of("arena:\n  area:\nfire: {}\n"), "x.yaml:2: arena.area: expected a number, got nothing");
    EXPECT_STARTS_WITH(error_of("glbs:\n  r_est: 2.5\n"), "x.yaml:2: glbs.r_est: expected an integer, got '2.5'");
    EXPECT_STARTS_WITH(error_of("comm:\n  line_of_sight: yes\n"),
                       "x.yaml:2: comm.line_of_sight: expected true or false");
    EXPECT_STARTS_WITH(error_of("clock:\n  mode: fast\n"), "x.yaml:2: clock.mode: expected lockstep or realtime");
    EXPECT_STARTS_WITH(error_of("arena: 7\n"), "x.yaml:1: arena: expected a map");
    EXPECT_STARTS_WITH(error_of("seed: one\n"), "x.yaml:1: seed: expected a non-negative integer");
    EXPECT_STARTS_WITH(error_of("clock:\n  tick: .inf\n"), "x.yaml:2: clock.tick: expected a number");
}

TEST(LoaderErrors, WrongSequenceShape)
{
    EXPECT_STARTS_WITH(error_of("robot:\n  proximity_angles_deg: [1, 2, 3]\n"),
                       "x.yaml:2: robot.proximity_angles_deg: expected exactly 8 numbers, got 3");
    EXPECT_STARTS_WITH(error_of("robot:\n  proximity_angles_deg:\n    - 0\n    - 1\n    - 2\n    - x\n"
                                "    - 4\n    - 5\n    - 6\n    - 7\n"),
                       "x.yaml:6: robot.proximity_angles_deg[3]: expected a number, got 'x'");
    EXPECT_STARTS_WITH(error_of("robot:\n  proximity_angles_deg: [0, 1, 2, 3, 4, 5, 6, 360]\n"),
                       "x.yaml:2: robot.proximity_angles_deg[7]: must be in [0, 360)");
    EXPECT_STARTS_WITH(error_of("robot:\n  ground_sensors: [[0.03, 0], [0.03, 0]]\n"),
                       "x.yaml:2: robot.ground_sensors: expected exactly 3 [x, y] pairs, got 2");
    EXPECT_STARTS_WITH(error_of("robot:\n  ground_sensors:\n    - [0.03, 0]\n    - [0.03]\n    - [0.03, 0]\n"),
                       "x.yaml:4: robot.ground_sensors[1]: expected an [x, y] pair");
}

TEST(LoaderErrors, OutOfRange)
{
    EXPECT_EQ(error_of("clock:\n  tick: 0\n"), "x.yaml:2: clock.tick: must be in (0, 1], got '0'");
    EXPECT_STARTS_WITH(error_of("clock:\n  tick: 1.5\n"), "x.yaml:2: clock.tick: must be in (0, 1]");
    EXPECT_STARTS_WITH(error_of("clock:\n  duration: 2e6\n"), "x.yaml:2: clock.duration: must be in (0, 1e6]");
    EXPECT_STARTS_WITH(error_of("clock:\n  dead_robot_timeout: 1e300\n"),
                       "x.yaml:2: clock.dead_robot_timeout: must be in (0, 3600]");
    EXPECT_STARTS_WITH(error_of("clock:\n  startup_timeout: 3601\n"),
                       "x.yaml:2: clock.startup_timeout: must be in (0, 3600]");
    EXPECT_STARTS_WITH(error_of("arena:\n  area: -1\n"), "x.yaml:2: arena.area: must be in (0, 10000]");
    EXPECT_STARTS_WITH(error_of("swarm:\n  density: -0.5\n"), "x.yaml:2: swarm.density: must be >= 0");
    EXPECT_STARTS_WITH(error_of("swarm:\n  robots: 0\n"), "x.yaml:2: swarm.robots: must be in [1, 1000]");
    EXPECT_STARTS_WITH(error_of("swarm:\n  robots: 99999999999999999999\n"),
                       "x.yaml:2: swarm.robots: must be in [1, 1000]");
    EXPECT_STARTS_WITH(error_of("robot:\n  body_radius: 0\n"), "x.yaml:2: robot.body_radius: must be > 0");
    EXPECT_STARTS_WITH(error_of("dds:\n  domain: 233\n"),
                       "x.yaml:2: dds.domain: must be auto or an integer in [0, 232]");
    EXPECT_STARTS_WITH(error_of("dds:\n  domain: 'auto'\n"),
                       "x.yaml:2: dds.domain: must be auto or an integer in [0, 232]");
    EXPECT_STARTS_WITH(error_of("dds:\n  domain: 7.5\n"),
                       "x.yaml:2: dds.domain: must be auto or an integer in [0, 232]");
    EXPECT_STARTS_WITH(error_of("glbs:\n  r_est: 0\n"), "x.yaml:2: glbs.r_est: must be in [1, 1000]");
    EXPECT_STARTS_WITH(error_of("glbs:\n  delta_r_sync: -1\n"), "x.yaml:2: glbs.delta_r_sync: must be in [0, 1000]");
    EXPECT_STARTS_WITH(error_of("glbs:\n  imposed_delay: -0.1\n"),
                       "x.yaml:2: glbs.imposed_delay: must be auto or a number of seconds >= 0, got '-0.1'");
    EXPECT_STARTS_WITH(error_of("comm:\n  range: 0\n"), "x.yaml:2: comm.range: must be > 0");
    EXPECT_STARTS_WITH(error_of("fire:\n  diameter: -1\n"), "x.yaml:2: fire.diameter: must be > 0");
    EXPECT_STARTS_WITH(error_of("chain:\n  period: 0\n"), "x.yaml:2: chain.period: must be > 0");
    EXPECT_STARTS_WITH(error_of("chain:\n  seal_until: -1\n"), "x.yaml:2: chain.seal_until: must be >= 0");
    EXPECT_STARTS_WITH(error_of("seed: -1\n"), "x.yaml:1: seed: must be an integer in [0, 18446744073709551615]");
    EXPECT_STARTS_WITH(error_of("seed: 18446744073709551616\n"), "x.yaml:1: seed: must be an integer in [0, ");
    EXPECT_EQ(load_config_text("seed: 18446744073709551615\n", "x.yaml").seed, 18446744073709551615u);
}

// ---- errors: inconsistent values ----------------------------------------------------------------

TEST(LoaderErrors, TooManyRobotsForTheArena)
{
    // 500 · π · 0.07² ≈ 7.7 m² > 3.5 m².
    const std::string msg = error_of("arena:\n  area: 7\nswarm:\n  robots: 500\n");
    EXPECT_STARTS_WITH(msg, "x.yaml:4: swarm.robots: 500 robots do not fit the arena");
    // Derived N: reported at the density.
    EXPECT_STARTS_WITH(error_of("swarm:\n  density: 100\n"), "x.yaml:2: swarm.robots: 700 robots do not fit");
    EXPECT_STARTS_WITH(error_of("swarm:\n  density: 0\n"),
                       "x.yaml:2: swarm.density: round(arena.area x swarm.density)");
}

TEST(LoaderErrors, ADiscoveryServerWithSecurityIsRefusedWithFastDdssReason)
{
    EXPECT_STARTS_WITH(error_of("dds:\n  security: on\n  discovery: server\n"),
                       "x.yaml:3: dds.discovery: server does not go with dds.security: on: Fast DDS 2.9.1's discovery "
                       "server aborts");
    EXPECT_TRUE(load_config_text("dds:\n  discovery: server\n", "x.yaml").dds.discovery_server);
}

TEST(LoaderErrors, FireLargerThanArena)
{
    // side of 7 m² ≈ 2.65 m
    EXPECT_STARTS_WITH(error_of("fire:\n  diameter: 3\n"),
                       "x.yaml:2: fire.diameter: must be smaller than the arena side");
    EXPECT_STARTS_WITH(error_of("arena:\n  area: 0.25\nswarm:\n  robots: 1\nglbs: {r_est: 1, delta_r_sync: 0, "
                                "delta_r_async: 0}\n"),
                       "x.yaml:2: fire.diameter: must be smaller than the arena side");
}

TEST(LoaderErrors, OtherInconsistencies)
{
    EXPECT_STARTS_WITH(error_of("robot:\n  wheel_base: 0.08\n"),
                       "x.yaml:2: robot.wheel_base: must be <= 2 x robot.body_radius");
    EXPECT_STARTS_WITH(error_of("robot:\n  cruise_speed: 0.2\n"),
                       "x.yaml:2: robot.cruise_speed: must be <= robot.max_wheel_speed");
    EXPECT_STARTS_WITH(error_of("robot:\n  ground_sensors: [[0.03, 0], [0.05, 0], [0.03, 0]]\n"),
                       "x.yaml:2: robot.ground_sensors[1]: must lie under the body");
    EXPECT_STARTS_WITH(error_of("comm:\n  range: 0.05\n"), "x.yaml:2: comm.range: must be > 2 x robot.body_radius");
    EXPECT_STARTS_WITH(error_of("chain:\n  period: 0.05\n"), "x.yaml:2: chain.period: must be >= clock.tick");
    EXPECT_STARTS_WITH(error_of("clock:\n  duration: 0.01\n"),
                       "x.yaml:2: clock.duration: must be at least one clock.tick");
    EXPECT_NO_THROW(load_config_text("swarm:\n  robots: 6\n", "x.yaml")); // too few for R_async: a result, not an error
}

TEST(LoaderErrors, TopLevelNotAMap)
{
    EXPECT_STARTS_WITH(error_of("- 1\n- 2\n"), "x.yaml:1: (top level): expected a map of sections");
    EXPECT_STARTS_WITH(error_of("just text\n"), "x.yaml:1: (top level): expected a map of sections");
}

TEST(LoaderErrors, YamlSyntaxErrorGivesLine)
{
    const std::string msg = error_of("seed: 1\narena:\n  area: 7\n   bad: 2\n");
    EXPECT_STARTS_WITH(msg, "x.yaml:4: YAML syntax: ");
    EXPECT_STARTS_WITH(error_of("seed: 1\nrobot:\n  proximity_angles_deg: [1, 2\n"), "x.yaml:4: YAML syntax: ");
}

TEST(LoaderErrors, MissingFile)
{
    const std::string path = std::string(SWARM_SOURCE_DIR) + "/config/no-such-file.yaml";
    try {
        load_config(path);
        FAIL() << "no ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_STARTS_WITH(std::string(e.what()), path + ": cannot open");
    }
}

TEST(LoaderErrors, MessagesStayOnOneLine)
{
    EXPECT_STARTS_WITH(error_of("arena:\n  area: |\n    7\n    8\n"),
                       "x.yaml:2: arena.area: expected a number, got the string '7\\n8");
}

// ---- overrides ----------------------------------------------------------------------------------

TEST(Overrides, ParseSplitsAtFirstEquals)
{
    const ConfigOverride o = parse_override("robot.ground_sensors=[[0.03,0],[0.03,0],[0.03,0]]");
    EXPECT_EQ(o.key, "robot.ground_sensors");
    EXPECT_EQ(o.value, "[[0.03,0],[0.03,0],[0.03,0]]");
    const ConfigOverride eq = parse_override("clock.mode=a=b");
    EXPECT_EQ(eq.key, "clock.mode");
    EXPECT_EQ(eq.value, "a=b");
    EXPECT_EQ(parse_override("arena.area=").value, "");
}

TEST(Overrides, BadSyntaxThrows)
{
    EXPECT_THROW(parse_override("arena.area"), ConfigError);
    EXPECT_THROW(parse_override("=14"), ConfigError);
    EXPECT_THROW(parse_override(" =14"), ConfigError);
    EXPECT_THROW(parse_override(""), ConfigError);
    try {
        parse_override("arena.area14");
    } catch (const ConfigError& e) {
        EXPECT_STARTS_WITH(std::string(e.what()), "--set arena.area14: ");
    }
}

TEST(Overrides, UnknownKeyNamesTheOverride)
{
    const std::string msg = error_of_set("arena.aera=14");
    EXPECT_STARTS_WITH(msg, "--set arena.aera=14: arena.aera: unknown key");
    EXPECT_CONTAINS(msg, "area");
    EXPECT_STARTS_WITH(error_of_set("arnea.area=14"), "--set arnea.area=14: arnea: unknown key");
    // test/fuzz/corpus/config_loader/regression-empty-first-name: the path was empty.
    EXPECT_STARTS_WITH(error_of_set(".area=14"), "--set .area=14: .area: unknown key");
    EXPECT_STARTS_WITH(error_of_set("arena.area.x=14"), "--set arena.area.x=14: arena.area.x: arena.area is a value");
    EXPECT_STARTS_WITH(error_of_set("arena={aera: 14}"), "--set arena={aera: 14}: arena.aera: unknown key");
}

TEST(Overrides, WrongTypeOrRangeNamesTheOverride)
{
    EXPECT_EQ(error_of_set("arena.area=abc", "arena:\n  area: 14\n"),
              "--set arena.area=abc: arena.area: expected a number, got 'abc'");
    EXPECT_STARTS_WITH(error_of_set("dds.domain=300"),
                       "--set dds.domain=300: dds.domain: must be auto or an integer in [0, 232]");
    EXPECT_STARTS_WITH(error_of_set("arena.area="), "--set arena.area=: arena.area: expected a number, got nothing");
    EXPECT_STARTS_WITH(error_of_set("arena.area=[1, 2"),
                       "--set arena.area=[1, 2: arena.area: the value is not valid YAML");
    // An inconsistency caused by an override is reported at the override.
    EXPECT_STARTS_WITH(error_of_set("fire.diameter=5"), "--set fire.diameter=5: fire.diameter: must be smaller");
}

TEST(Overrides, ReplaceFileValuesAndAcceptFlowValues)
{
    const ScenarioConfig c = load_config_text(
        "arena:\n  area: 7\ncomm:\n  line_of_sight: true\n", "x.yaml",
        {parse_override("arena.area=28"), parse_override("comm.line_of_sight=false"),
         parse_override("robot.proximity_angles_deg=[0,45,90,135,180,225,270,315]"), parse_override("seed=42"),
         parse_override("glbs={r_est: 5, delta_r_sync: 1}"), parse_override("arena.area=14")});
    EXPECT_EQ(c.arena.area, 14.0); // the last override wins
    EXPECT_EQ(c.swarm.robots, 42);
    EXPECT_FALSE(c.comm.line_of_sight);
    EXPECT_EQ(c.robot.proximity_angles_deg[1], 45.0);
    EXPECT_EQ(c.seed, 42u);
    EXPECT_EQ(c.glbs.r_est, 5);
    EXPECT_EQ(c.glbs.delta_r_sync, 1);
    EXPECT_EQ(c.glbs.delta_r_async, 1);
}

TEST(Overrides, FileErrorsStillNameTheFileLine)
{
    // The override fixes nothing about a broken file key elsewhere.
    EXPECT_STARTS_WITH(error_of_set("arena.area=14", "seed: 1\nclock:\n  tick: 0\n"), "x.yaml:3: clock.tick: ");
}

// ---- snapshot -----------------------------------------------------------------------------------

TEST(ToYaml, RoundTripsEveryField)
{
    ScenarioConfig c = load_config(default_yaml);
    EXPECT_EQ(load_config_text(to_yaml(c), "snap"), c);

    // Values with no short decimal form, and every field away from its default.
    c.seed = 18446744073709551615u;
    c.clock.mode = ClockMode::realtime;
    c.clock.tick = 0.1 + 0.2;
    c.clock.duration = 1e6 / 3.0;
    c.clock.dead_robot_timeout = 7.25;
    c.clock.startup_timeout = 1.0 / 7.0;
    c.arena.area = 28.0;
    c.swarm.density = 2.0 / 3.0;
    c.swarm.robots = 17; // not round(area × density): the snapshot must keep it
    c.robot.body_radius = 0.0351;
    c.robot.wheel_base = 0.0529;
    c.robot.cruise_speed = 0.123456789012345678;
    c.robot.max_wheel_speed = 0.13;
    c.robot.proximity_range = 0.11;
    c.robot.proximity_angles_deg = {0, 44.9, 90.1, 135, 180, 225, 270, 359.999999};
    c.robot.ground_sensors = {Vec2{0.031, -0.0091}, Vec2{0.031, 1e-9}, Vec2{0.031, 0.0091}};
    c.random_walk.mean_leg = 3.3;
    c.random_walk.max_turn = 0.7;
    c.random_walk.avoid_threshold = 0.2;
    c.comm.range = 0.5;
    c.comm.line_of_sight = false;
    c.fire.diameter = 0.7;
    c.chain.period = 1.5;
    c.chain.seal_until = 90.5;
    c.glbs.r_est = 3;
    c.glbs.delta_r_sync = 3;
    c.glbs.delta_r_async = 2;
    c.glbs.imposed_delay = 2.1;
    c.dds.domain = 232;

    const std::string text = to_yaml(c);
    EXPECT_CONTAINS(text, "  robots: 17\n");
    EXPECT_EQ(load_config_text(text, "snap"), c);
}

TEST(ConfigDifferences, NameEveryKeyThatDiffersWithBothValuesAndNothingForEqualConfigs)
{
    const auto a = load_config(default_yaml);
    EXPECT_TRUE(config_differences(a, a).empty());
    const auto b = load_config(default_yaml, {parse_override("chain.period=1.5"), parse_override("seed=9")});
    EXPECT_EQ(config_differences(a, b), (std::vector<std::string>{"seed: 1, not 9", "chain.period: 2.0, not 1.5"}));
}

TEST(LoaderErrors, AnAutoDelayNeedsThePapersTriggerTheReadyStateAndOrderedBounds)
{
    EXPECT_STARTS_WITH(error_of("glbs:\n  imposed_delay: auto\n  trigger: local\n"),
                       "x.yaml:2: glbs.imposed_delay: auto needs glbs.trigger paper (the other triggers have no Δt), "
                       "got local");
    EXPECT_STARTS_WITH(error_of("glbs:\n  ready_on: block\n  imposed_delay: auto\n"),
                       "x.yaml:3: glbs.imposed_delay: auto needs glbs.ready_on state");
    EXPECT_STARTS_WITH(error_of("glbs:\n  delay_bounds: [30, 5]\n"),
                       "x.yaml:2: glbs.delay_bounds: the least Δt must not exceed the largest, got [30, 5]");
    EXPECT_STARTS_WITH(error_of("glbs:\n  imposed_delay: soon\n"),
                       "x.yaml:2: glbs.imposed_delay: must be auto or a number of seconds >= 0");
    EXPECT_STARTS_WITH(error_of("glbs:\n  imposed_delay: \"auto\"\n"),
                       "x.yaml:2: glbs.imposed_delay: must be auto or a number of seconds >= 0");
}

TEST(ToYaml, AnAutoDelayRoundTripsAsAutoAndANumberStaysANumber)
{
    const auto c = load_config_text("glbs:\n  imposed_delay: auto\n  delay_bounds: [3, 90]\n", "x.yaml");
    EXPECT_TRUE(c.glbs.auto_delay);
    EXPECT_EQ(c.glbs.delay_bounds, (std::array<double, 2>{3.0, 90.0}));
    EXPECT_CONTAINS(to_yaml(c), "  imposed_delay: auto\n");
    EXPECT_EQ(load_config_text(to_yaml(c), "snap"), c);
    const auto fixed = load_config_text("glbs:\n  imposed_delay: 12.5\n", "x.yaml");
    EXPECT_FALSE(fixed.glbs.auto_delay);
    EXPECT_EQ(fixed.glbs.imposed_delay, 12.5);
    EXPECT_FALSE(load_config(default_yaml).glbs.auto_delay);
}

TEST(ToYaml, AnAutomaticDomainIsTheDefaultAndRoundTripsAsAuto)
{
    const auto c = load_config(default_yaml);
    EXPECT_EQ(c.dds.domain, DdsConfig::auto_domain);
    EXPECT_CONTAINS(to_yaml(c), "  domain: auto\n");
    EXPECT_EQ(load_config_text(to_yaml(c), "snap"), c);
    EXPECT_EQ(load_config_text("dds:\n  domain: 0\n", "x.yaml").dds.domain, 0);
}

TEST(ToYaml, DefaultSnapshotWritesRobotsExplicitly)
{
    const std::string text = to_yaml(load_config(default_yaml));
    EXPECT_CONTAINS(text, "  robots: 21\n");
    // With robots explicit, changing the area keeps N (the snapshot reproduces the run).
    EXPECT_EQ(load_config_text(text, "snap", {parse_override("arena.area=14")}).swarm.robots, 21);
}

TEST(Loader, IsReentrant)
{
    // No state survives a load: an error, then the same text succeeds, then different text differs.
    EXPECT_THROW(load_config_text("arena: {aera: 1}\n", "a.yaml"), ConfigError);
    EXPECT_EQ(load_config_text("arena: {area: 14}\n", "b.yaml").swarm.robots, 42);
    EXPECT_EQ(load_config_text("", "c.yaml").swarm.robots, 21);
}

TEST(Loader, ByzantineRobotsAreAListOfRobotAndKindCheckedAgainstTheSwarm)
{
    const auto c = load_config_text("swarm:\n  robots: 5\nbyzantine:\n  - {robot: 4, kind: equivocate}\n"
                                    "  - {robot: 1, kind: spam}\n",
                                    "b.yaml");
    ASSERT_EQ(c.byzantine.size(), 2u);
    EXPECT_EQ(c.byzantine[0], (ByzantineRobot{4, ByzantineKind::equivocate}));
    EXPECT_EQ(c.byzantine[1], (ByzantineRobot{1, ByzantineKind::spam}));
    EXPECT_EQ(load_config_text("byzantine: {robot: 2, kind: withhold}\n", "one.yaml").byzantine.size(), 1u)
        << "one map is one robot";
    EXPECT_TRUE(load_config_text("", "none.yaml").byzantine.empty()) << "honest by default";

    EXPECT_EQ(error_of("swarm:\n  robots: 5\nbyzantine: [{robot: 5, kind: spam}]\n"),
              "x.yaml:3: byzantine[0].robot: robot 5 is not one of the swarm's 5 robots");
    EXPECT_NE(error_of("byzantine:\n  - {robot: 1, kind: lies}\n")
                  .find("x.yaml:2: byzantine[0].kind: expected one of "
                        "forged_seal, out_of_turn"),
              std::string::npos);
    EXPECT_NE(error_of("byzantine: [{robot: 1.5, kind: spam}]\n").find("byzantine[0].robot: expected a robot id"),
              std::string::npos);
    EXPECT_NE(error_of("byzantine: [{robot: 1}]\n").find("byzantine[0]: expected {robot: K, kind: NAME}"),
              std::string::npos);
    EXPECT_NE(error_of("byzantine: spam\n").find("byzantine: expected a list of {robot: K, kind: NAME} maps"),
              std::string::npos);
    // Listed twice (issue 24: 300,000 entries ran at 770 MB): one kind a robot, so at most N entries.
    EXPECT_EQ(error_of("byzantine:\n  - {robot: 1, kind: spam}\n  - {robot: 1, kind: withhold}\n"),
              "x.yaml:3: byzantine[1].robot: robot 1 is listed already (byzantine[0]): one kind a robot");
}

} // namespace
} // namespace swarm
