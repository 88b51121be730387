#include "common/json.hpp"
#include "run/metrics/run_logs.hpp"

#include <gtest/gtest.h>

#include <map>

namespace swarm::metrics {
namespace {

std::string block(char digit) { return std::string(64, digit); }
std::string address(char digit) { return std::string(40, digit); }
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

const std::string genesis(64, 'd');

// A final line whose head knows no fire.
std::string final_line(int tick, char address_digit = '1')
{
    return "{\"tick\":" + std::to_string(tick) + ",\"final\":{\"height\":40,\"head\":" + quoted(block('f')) +
           ",\"td\":70,\"address\":" + quoted(address(address_digit)) + ",\"genesis\":" + quoted(genesis) +
           ",\"fire\":null}}\n";
}

TEST(RunLogs, ReadsRequestsBlockChangesRevertsAndTheFinalHead)
{
    const std::string text =
        "{\"tick\":123,\"t_ms\":12300,\"request\":[\"report_fire\"]}\n"
        "{\"tick\":150,\"request\":[\"confirm_fire\"],\"behaviour\":\"detect_fire\"}\n"
        "\n"
        "{\"tick\":812,\"t_ms\":81200,\"in\":3,\"out\":2,\"glbs\":[\"async_switched\",\"in_r_async\"],"
        "\"switch_block\":" +
        quoted(block('5')) +
        ",\"behaviour\":\"navigate_to_fire\"}\n"
        "{\"tick\":900,\"request\":[\"confirm_arrival\"],\"glbs\":[\"in_r_sync\",\"arrived\"]}\n"
        "{\"tick\":950,\"glbs\":[\"sync_ready\",\"extinguisher\"],\"ready_block\":" +
        quoted(block('b')) +
        ",\"ready_ms\":94800,\"trigger_ms\":104800,"
        "\"reverted\":[{\"nonce\":3,\"call\":\"confirm_arrival\",\"reason\":\"not_in_r_async\"}]}\n"
        "{\"tick\":1048,\"water\":\"on\",\"behaviour\":\"extinguish\"}\n"
        "{\"tick\":2000,\"final\":{\"height\":40,\"head\":" +
        quoted(block('f')) + ",\"td\":70,\"address\":" + quoted(address('a')) + ",\"genesis\":" + quoted(genesis) +
        ",\"fire\":{\"switch_block\":" + quoted(block('5')) + ",\"ready_block\":" + quoted(block('b')) +
        ",\"ready_ms\":94800,\"trigger_ms\":104800,\"r_async\":[" + quoted(address('a')) + "," + quoted(address('c')) +
        "],\"r_sync\":[" + quoted(address('c')) + "],\"extinguishers\":[]}}}\n";
    const RobotRecord r = parse_robot_events(text, 3, "node-3.jsonl");
    EXPECT_EQ(r.id, 3);
    EXPECT_EQ(*r.first_report(), 123);
    EXPECT_EQ(*r.confirm, 150);
    EXPECT_EQ(*r.arrival, 900);
    EXPECT_EQ(r.switch_views, (std::vector<BlockView>{{812, block('5')}}));
    EXPECT_EQ(r.ready_views, (std::vector<BlockView>{{950, block('b')}}));
    EXPECT_EQ(r.reverted, 1);
    ASSERT_TRUE(r.final.has_value());
    EXPECT_EQ(r.final->height, 40u);
    EXPECT_EQ(r.final->head, block('f'));
    EXPECT_EQ(r.final->td, 70u);
    EXPECT_EQ(r.final->address, address('a'));
    ASSERT_TRUE(r.final->fire.has_value());
    EXPECT_EQ(*r.final->fire->switch_block, block('5'));
    EXPECT_EQ(*r.final->fire->ready_block, block('b'));
    EXPECT_EQ(*r.final->fire->ready_ms, 94800);
    EXPECT_EQ(*r.final->fire->trigger_ms, 104800);
    EXPECT_EQ(r.final->fire->r_async, (std::vector<std::string>{address('a'), address('c')}));
    EXPECT_EQ(r.final->fire->r_sync, (std::vector<std::string>{address('c')}));
    EXPECT_TRUE(r.final->fire->extinguishers.empty());
}

TEST(RunLogs, UnknownFieldsAreIgnored)
{
    const RobotRecord r = parse_robot_events(
        "{\"tick\":5,\"whatever\":[{\"a\":null}],\"x\":-2.5,\"s\":\"q\\\"uote\",\"glbs\":[\"fire_known\",\"new_fact\"],"
        "\"net\":{\"lost\":1,\"cut\":0,\"overflow\":0,\"later\":3}}\n" +
            final_line(9),
        0, "n");
    EXPECT_TRUE(r.switch_views.empty());
    EXPECT_FALSE(r.final->fire.has_value());
}

TEST(RunLogs, BlockViewsRecordEveryChangeThroughReorgs)
{
    const RobotRecord r = parse_robot_events(
        "{\"tick\":8,\"switch_block\":null}\n" // no block yet: not a change
        "{\"tick\":10,\"switch_block\":" +
            quoted(block('1')) +
            "}\n"
            "{\"tick\":20,\"ready_block\":" +
            quoted(block('2')) +
            ",\"ready_ms\":1800,\"trigger_ms\":11800}\n"
            "{\"tick\":30,\"switch_block\":" +
            quoted(block('5')) +
            ",\"ready_block\":null}\n"
            "{\"tick\":31,\"request\":[\"report_fire\"]}\n{\"tick\":40,\"request\":[\"report_fire\"]}\n"
            "{\"tick\":45,\"ready_block\":" +
            quoted(block('b')) + ",\"ready_ms\":4400,\"trigger_ms\":14400}\n" + final_line(50),
        0, "n");
    EXPECT_EQ(r.switch_views, (std::vector<BlockView>{{10, block('1')}, {30, block('5')}}));
    EXPECT_EQ(r.ready_views, (std::vector<BlockView>{{20, block('2')}, {30, std::nullopt}, {45, block('b')}}));
    EXPECT_EQ(*r.first_report(), 31) << "the first request counts";
}

void expect_error(const std::string& text, const std::string& where, bool declared_dead = false)
{
    try {
        (void)parse_robot_events(text, 0, "run/events/node-0.jsonl", declared_dead);
        FAIL() << "no error for " << text;
    } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
}

TEST(RunLogs, ErrorsNameFileAndLine)
{
    expect_error("{\"tick\":1}\n{\"tick\":2,\"glbs\":[\"a\"\n", "run/events/node-0.jsonl:2:");
    expect_error("{\"tick\":1}\n\n{\"glbs\":[]}\n", "run/events/node-0.jsonl:3: missing or bad \"tick\"");
    expect_error("[1,2]\n", "node-0.jsonl:1: expected a JSON object");
    expect_error("{\"tick\":1,\"glbs\":\"sync_ready\"}\n", ":1: \"glbs\" must be an array");
    expect_error("{\"tick\":1} x\n", ":1: column");
    expect_error("{\"tick\":1,\"glbs\":[\"sync_ready\"],\"ready_ms\":\"soon\"}\n" + final_line(2), ":1: \"ready_ms\"");
    expect_error("{\"tick\":1,\"switch_block\":\"ABC\"}\n", ":1: \"switch_block\" must be a block hash");
    expect_error("{\"tick\":1,\"ready_block\":" + quoted(block('b')) + "}\n",
                 ":1: a \"ready_block\" needs \"ready_ms\" and \"trigger_ms\"");
    expect_error("{\"tick\":1,\"reverted\":{}}\n", ":1: \"reverted\" must be an array");
}

TEST(RunLogs, AKnownFieldIsReadAsItsRecordSaysEvenWhereTheMetricsDoNotUseIt)
{
    // The line is read through the record the node writes it with (node/robot/event_record.hpp).
    expect_error("{\"tick\":5,\"net\":{\"lost\":1}}\n", ":1: the \"net\" object has no \"cut\"");
    expect_error("{\"tick\":5,\"sealed\":[\"ab\"]}\n",
                 ":1: \"sealed\" must hold block hashes (64 lowercase hex digits)");
    expect_error("{\"tick\":5,\"head\":[{\"hash\":\"" + std::string(64, 'a') + "\",\"height\":-1,\"reorg\":false}]}\n",
                 ":1: \"height\" must be a non-negative integer");
}

// test/fuzz/corpus/event_log/regression-ticks-back: lines out of order were read as if in order.
TEST(RunLogs, TicksThatGoBackAreAnErrorNamingFileAndLine)
{
    expect_error("{\"tick\":750}\n{\"tick\":527,\"switch_block\":" + quoted(block('5')) + "}\n" + final_line(900),
                 "run/events/node-0.jsonl:2: \"tick\" 527 after 750: the lines of a log go forward in time");
    // One tick may have several lines (the fire log's water and fire-out lines, an event line and
    // the final line).
    EXPECT_NO_THROW((void)parse_robot_events("{\"tick\":9}\n" + final_line(9), 0, "node-0.jsonl"));
    EXPECT_THROW((void)parse_fire_log("{\"tick\":9,\"fire_out\":true}\n{\"tick\":8}\n", "fire.jsonl"), LogError);
}

TEST(RunLogs, AnEditedOrSplicedLogIsAnErrorNamingTheLine)
{
    const auto read = [](const std::string& text) {
        try {
            (void)parse_robot_events(text, 0, "node-0.jsonl", false, nullptr, 100);
        } catch (const LogError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const std::string before = "{\"tick\":26,\"t_ms\":2600,\"in\":1,\"out\":0}\n";
    // The probe's edit: robot 0's report moved a tick early, its t_ms left as written.
    EXPECT_EQ(read(before + "{\"tick\":26,\"t_ms\":2700,\"in\":0,\"out\":1,\"request\":[\"report_fire\"]}\n" +
                   final_line(30)),
              "node-0.jsonl:2: a second line for tick 26 (line 1 has tick 26): a node writes one line a tick");
    EXPECT_EQ(read("{\"tick\":26,\"t_ms\":2700,\"in\":0,\"out\":1}\n" + final_line(30)),
              "node-0.jsonl:1: \"t_ms\" 2700 is not tick 26's 2600 (clock.tick 100 ms)");
    EXPECT_EQ(read(before + "{\"tick\":27,\"t_ms\":2700,\"in\":0,\"out\":1}\n" + final_line(27)), "(accepted)");
    // A restarted node steps again the tick its killed process logged but never finished.
    const std::string restart =
        "{\"tick\":26,\"restart\":{\"reloaded_blocks\":4,\"height\":4,\"head\":" + quoted(block('4')) + "}}\n";
    EXPECT_EQ(read(before + restart + before + final_line(30)), "(accepted)");
    const RobotRecord r = parse_robot_events(before + restart + before + final_line(30), 0, "node-0.jsonl");
    ASSERT_EQ(r.restarts.size(), 1u);
    EXPECT_EQ(r.restarts[0].tick, 26u);
    EXPECT_EQ(r.restarts[0].reloaded_blocks, 4u);
}

TEST(RunLogs, TheFinalLineIsRequiredAndChecked)
{
    expect_error("{\"tick\":1}\n", "run/events/node-0.jsonl: no final line");
    expect_error("{\"tick\":1}\n{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\"}}\n",
                 "node-0.jsonl:2: the final line has no \"td\"");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"fire\":null}}\n",
                 "node-0.jsonl:1: the final line has no \"address\"");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"address\":\"" +
                     address('1') + "\"}}\n",
                 ":1: the final line has no \"genesis\"");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"address\":\"" +
                     address('1') + "\",\"genesis\":\"f00\",\"fire\":null}}\n",
                 ":1: \"genesis\" must be a block hash");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"address\":\"" +
                     address('1') + "\",\"genesis\":" + quoted(genesis) + "}}\n",
                 ":1: the final line has no \"fire\"");
    expect_error(final_line(5) + "{\"tick\":6}\n", ":2: a line after the final line (line 1)");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"address\":\"" +
                     address('1') + "\",\"genesis\":" + quoted(genesis) +
                     ",\"fire\":{\"switch_block\":null,\"ready_block\":" + quoted(block('b')) +
                     ",\"ready_ms\":1,\"trigger_ms\":2,\"r_async\":[],\"r_sync\":[],\"extinguishers\":[]}}}\n",
                 ":1: a \"ready_block\" without a \"switch_block\"");
    expect_error("{\"tick\":2,\"final\":{\"height\":4,\"head\":\"" + block('f') + "\",\"td\":7,\"address\":\"" +
                     address('1') + "\",\"genesis\":" + quoted(genesis) +
                     ",\"fire\":{\"switch_block\":null,\"ready_block\":null,\"ready_ms\":null,"
                     "\"trigger_ms\":null,\"r_async\":[\"robot-1\"],\"r_sync\":[],\"extinguishers\":[]}}}\n",
                 ":1: \"r_async\" must hold addresses");
}

TEST(RunLogs, ARobotDeclaredDeadMayEndWithoutAFinalLineAndMidLine)
{
    const std::string cut = "{\"tick\":1,\"request\":[\"report_fire\"]}\n{\"tick\":2,\"glbs\":[\"fire_kn";
    expect_error(cut, "node-0.jsonl:2:"); // alive: a broken log
    const RobotRecord r = parse_robot_events(cut, 0, "node-0.jsonl", true);
    EXPECT_EQ(*r.first_report(), 1);
    EXPECT_FALSE(r.final.has_value());
    EXPECT_TRUE(parse_robot_events("", 0, "node-0.jsonl", true).shot_views.empty());
}

TEST(RunLogs, ATornLastLineOfALiveRobotIsAnErrorNamingFileAndLine)
{
    // Cut at a line boundary's last byte: the JSON is whole, the newline is not.
    expect_error("{\"tick\":1}\n{\"tick\":2}", "run/events/node-0.jsonl:2: a torn last line");
    expect_error("{\"tick\":1}\n{\"tick\":2,\"glbs\":[\"fire_kn",
                 "run/events/node-0.jsonl:2: a torn last line (no newline at the end: the node was killed while "
                 "writing it, and world-summary.json does not declare robot 0 dead)");
}

TEST(RunLogs, ATornLastLineOfARobotDeclaredDeadIsIgnoredWithAWarningNamingFileAndLine)
{
    std::vector<std::string> warnings;
    const RobotRecord r = parse_robot_events("{\"tick\":1,\"request\":[\"report_fire\"]}\n{\"tick\":2,\"req", 3,
                                             "run/events/node-3.jsonl", true, &warnings);
    EXPECT_EQ(*r.first_report(), 1);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "run/events/node-3.jsonl:2: a torn last line, ignored (robot 3 was declared dead)");
    warnings.clear();
    (void)parse_robot_events("{\"tick\":1}\n", 3, "run/events/node-3.jsonl", true, &warnings);
    EXPECT_TRUE(warnings.empty()) << "whole lines only: nothing torn";
}

TEST(RunLogs, TheWorldSummarySaysHowFarTheWorldGotAndWhetherItWasInterrupted)
{
    const WorldSummary s = parse_world_summary("{\"ticks\":57,\"acknowledged\":[57],\"dead\":[],\"died_at\":[],"
                                               "\"invalid_actuations\":0,\"wall_seconds\":3.5,\"interrupted\":true}\n",
                                               "world-summary.json");
    EXPECT_EQ(s.ticks, 57u);
    EXPECT_TRUE(s.interrupted);
    EXPECT_TRUE(s.dead.empty());
    EXPECT_THROW((void)parse_world_summary("{\"interrupted\":1}", "world-summary.json"), LogError);
}

TEST(RunLogs, FireLog)
{
    const FireRecord none = parse_fire_log("{\"tick\":50,\"water_on\":[1],\"at_patch\":[]}\n", "fire.jsonl");
    EXPECT_FALSE(none.fire_out.has_value());
    const FireRecord out = parse_fire_log(
        "{\"tick\":50,\"water_on\":[1],\"at_patch\":[]}\n{\"tick\":60,\"fire_out\":true,\"shooters\":[1,2,3,4]}\n",
        "fire.jsonl");
    EXPECT_EQ(*out.fire_out, 60);
    EXPECT_EQ(out.shooters, (std::vector<int>{1, 2, 3, 4}));
    const FireRecord twice = parse_fire_log("{\"tick\":50,\"water_on\":[1],\"at_patch\":[]}\n"
                                            "{\"tick\":58,\"water_on\":[1,3],\"at_patch\":[3]}\n",
                                            "fire.jsonl");
    EXPECT_EQ(twice.first_water, (std::map<int, Tick>{{3, 58}})) << "each robot's first water-on at the patch";
    try {
        (void)parse_fire_log("{\"tick\":1}\n{\"tick\":2,\"fire_out\":1}\n", "fire.jsonl");
        FAIL();
    } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find("fire.jsonl:2:"), std::string::npos) << e.what();
    }
}

TEST(RunLogs, DeadRobotsFromTheWorldSummary)
{
    EXPECT_EQ(parse_dead_robots("{\"ticks\":200,\"acknowledged\":[200,200,57,200],\"dead\":[2],\"died_at\":[57],"
                                "\"invalid_actuations\":0,\"wall_seconds\":3.5,\"interrupted\":false}\n",
                                "world-summary.json"),
              (std::vector<int>{2}));
    EXPECT_THROW((void)parse_dead_robots("{\"dead\":[\"two\"]}", "world-summary.json"), LogError);
}

TEST(RunLogs, Delays)
{
    EXPECT_EQ(parse_delays("2:3:0.5"), (std::vector<double>{2.0, 2.5, 3.0}));
    EXPECT_THROW((void)parse_delays("2:3"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("2:x:1"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("3:2:1"), std::invalid_argument);
}

TEST(RunLogs, DelaysOfMoreThanTenThousandValuesOrNotFiniteAreRefused)
{
    EXPECT_EQ(parse_delays("0:9999:1").size(), 10000u);
    EXPECT_EQ(parse_delays("2:30:0.1").size(), 281u);
    EXPECT_THROW((void)parse_delays("0:10000:1"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("0:1e9:1e-9"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("0:inf:1"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("0:1:nan"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("0:1:1e-300"), std::invalid_argument);
}

TEST(RunLogs, ResultJsonRoundTrips)
{
    RunMetrics m;
    m.seed = 9;
    m.robots = 21;
    m.imposed_delay = 10.0;
    m.final_chain.head = block('f');
    m.final_chain.td = 70;
    m.final_chain.holders = 20;
    m.final_chain.agreeing = 21;
    m.shot_on_final_chain = false;
    m.final_chain.switch_block = block('5');
    m.milestones.t_a1 = {12.3, 4};
    m.failure = Failure::sync_not_ready;
    RobotTimes t;
    t.id = 4;
    t.address = address('4');
    t.in_r_async = true;
    t.report = 12.3;
    t.reverted = 2;
    m.robot_times.push_back(t);
    m.by_delay.push_back({2.5, false, true, {}});
    const JsonValue v = parse_json(to_json(m));
    EXPECT_EQ(v.find("seed")->integer, 9);
    EXPECT_EQ(v.find("robots")->integer, 21);
    EXPECT_EQ(v.find("final_chain")->find("head")->string, block('f'));
    EXPECT_EQ(v.find("final_chain")->find("td")->integer, 70);
    EXPECT_EQ(v.find("final_chain")->find("holders")->integer, 20);
    EXPECT_EQ(v.find("final_chain")->find("agreeing")->integer, 21);
    EXPECT_FALSE(v.find("success")->find("shot_on_final_chain")->boolean);
    EXPECT_EQ(v.find("final_chain")->find("switch_block")->string, block('5'));
    EXPECT_EQ(v.find("final_chain")->find("ready_block")->kind, JsonValue::Kind::null);
    EXPECT_DOUBLE_EQ(v.find("milestones")->find("t_a1")->number, 12.3);
    EXPECT_EQ(v.find("milestones")->find("t_s2")->kind, JsonValue::Kind::null);
    EXPECT_EQ(v.find("failure")->string, "sync_not_ready");
    EXPECT_EQ(v.find("success")->find("ground_truth")->kind, JsonValue::Kind::null);
    const JsonValue& robot = v.find("per_robot")->array.at(0);
    EXPECT_TRUE(robot.find("in_r_async")->boolean);
    EXPECT_EQ(robot.find("address")->string, address('4'));
    EXPECT_EQ(robot.find("reverted")->integer, 2);
    EXPECT_DOUBLE_EQ(v.find("by_delay")->array.at(0).find("delay")->number, 2.5);
    EXPECT_TRUE(v.find("by_delay")->array.at(0).find("ground_truth")->boolean);
}

TEST(RunLogs, ReadsEveryChangeOfTheShotView)
{
    const std::string text =
        "{\"tick\":600,\"glbs\":[\"sync_ready\",\"in_r_sync\",\"extinguisher\"],\"ready_block\":" + quoted(block('2')) +
        ",\"ready_ms\":59800,\"trigger_ms\":69800}\n"
        "{\"tick\":605,\"glbs_lost\":[\"sync_ready\"],\"ready_block\":null}\n"
        "{\"tick\":640,\"glbs\":[\"sync_ready\"],\"ready_block\":" +
        quoted(block('b')) +
        ",\"ready_ms\":64000,\"trigger_ms\":74000}\n"
        "{\"tick\":645,\"ready_block\":null}\n" // the ready block goes, the fact not yet: not ready
        "{\"tick\":650,\"in\":2}\n" +
        final_line(700);
    const RobotRecord r = parse_robot_events(text, 0, "node-0.jsonl");
    ASSERT_EQ(r.shot_views.size(), 4u);
    EXPECT_EQ(r.shot_views[0], (RobotRecord::ShotView{600, 59800, true}));
    EXPECT_EQ(r.shot_views[1], (RobotRecord::ShotView{605, std::nullopt, true}));
    EXPECT_EQ(r.shot_views[2], (RobotRecord::ShotView{640, 64000, true}));
    EXPECT_EQ(r.shot_views[3], (RobotRecord::ShotView{645, std::nullopt, true}));
}

} // namespace
} // namespace swarm::metrics
