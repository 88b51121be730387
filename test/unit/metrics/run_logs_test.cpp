#include "world/metrics/json.hpp"
#include "world/metrics/run_logs.hpp"

#include <gtest/gtest.h>

namespace swarm::metrics {
namespace {

TEST(RunLogs, ReadsRequestsFactsAndReadyTimes) {
    const std::string text =
        "{\"tick\":123,\"t_ms\":12300,\"request\":[\"report_fire\"]}\n"
        "{\"tick\":150,\"request\":[\"confirm_fire\"],\"behaviour\":\"detect_fire\"}\n"
        "\n"
        "{\"tick\":812,\"t_ms\":81200,\"in\":3,\"out\":2,\"glbs\":[\"async_switched\",\"in_r_async\"],"
        "\"behaviour\":\"navigate_to_fire\"}\n"
        "{\"tick\":900,\"request\":[\"confirm_arrival\"],\"glbs\":[\"in_r_sync\",\"arrived\"]}\n"
        "{\"tick\":950,\"glbs\":[\"sync_ready\",\"extinguisher\"],\"ready_ms\":94800,\"trigger_ms\":104800}\n"
        "{\"tick\":1048,\"water\":\"on\",\"behaviour\":\"extinguish\"}\n"
        "{\"tick\":2000,\"final\":{\"height\":40,\"peers\":[1,2],\"nested\":{\"x\":1.5e3,\"ok\":true}}}\n";
    const RobotRecord r = parse_robot_events(text, 3, "node-3.jsonl");
    EXPECT_EQ(r.id, 3);
    EXPECT_EQ(*r.report, 123);
    EXPECT_EQ(*r.confirm, 150);
    EXPECT_EQ(*r.async_switched, 812);
    EXPECT_EQ(*r.arrival, 900);
    EXPECT_EQ(*r.sync_ready, 950);
    EXPECT_EQ(*r.ready_ms, 94800);
    EXPECT_EQ(*r.trigger_ms, 104800);
    EXPECT_TRUE(r.in_r_async);
    EXPECT_TRUE(r.in_r_sync);
    EXPECT_TRUE(r.extinguisher);
}

TEST(RunLogs, UnknownFieldsAreIgnored) {
    const RobotRecord r = parse_robot_events(
        "{\"tick\":5,\"whatever\":[{\"a\":null}],\"x\":-2.5,\"s\":\"q\\\"uote\",\"glbs\":[\"fire_known\",\"new_fact\"]}\n",
        0, "n");
    EXPECT_FALSE(r.async_switched.has_value());
    EXPECT_FALSE(r.in_r_async);
}

TEST(RunLogs, FirstOccurrenceWinsWhenAFactRepeats) {
    const RobotRecord r = parse_robot_events(
        "{\"tick\":10,\"glbs\":[\"async_switched\"]}\n"
        "{\"tick\":20,\"glbs\":[\"sync_ready\"],\"ready_ms\":1800,\"trigger_ms\":11800}\n"
        "{\"tick\":30,\"glbs\":[\"async_switched\",\"sync_ready\"],\"ready_ms\":2800,\"trigger_ms\":12800}\n"
        "{\"tick\":31,\"request\":[\"report_fire\"]}\n{\"tick\":40,\"request\":[\"report_fire\"]}\n",
        0, "n");
    EXPECT_EQ(*r.async_switched, 10);
    EXPECT_EQ(*r.sync_ready, 20);
    EXPECT_EQ(*r.ready_ms, 1800);
    EXPECT_EQ(*r.report, 31);
}

void expect_error(const std::string& text, const std::string& where) {
    try {
        (void)parse_robot_events(text, 0, "run/events/node-0.jsonl");
        FAIL() << "no error for " << text;
    } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
}

TEST(RunLogs, ErrorsNameFileAndLine) {
    expect_error("{\"tick\":1}\n{\"tick\":2,\"glbs\":[\"a\"\n", "run/events/node-0.jsonl:2:");
    expect_error("{\"tick\":1}\n\n{\"glbs\":[]}\n", "run/events/node-0.jsonl:3: missing or bad \"tick\"");
    expect_error("[1,2]\n", "node-0.jsonl:1: expected a JSON object");
    expect_error("{\"tick\":1,\"glbs\":\"sync_ready\"}\n", ":1: \"glbs\" must be an array");
    expect_error("{\"tick\":1} x\n", ":1: column");
    expect_error("{\"tick\":1,\"glbs\":[\"sync_ready\"],\"ready_ms\":\"soon\"}\n", ":1: \"ready_ms\"");
}

TEST(RunLogs, FireLog) {
    const FireRecord none = parse_fire_log("{\"tick\":50,\"water_on\":[1],\"at_patch\":[]}\n", "fire.jsonl");
    EXPECT_FALSE(none.fire_out.has_value());
    const FireRecord out = parse_fire_log(
        "{\"tick\":50,\"water_on\":[1],\"at_patch\":[]}\n{\"tick\":60,\"fire_out\":true,\"shooters\":[1,2,3,4]}\n",
        "fire.jsonl");
    EXPECT_EQ(*out.fire_out, 60);
    EXPECT_EQ(out.shooters, (std::vector<int>{1, 2, 3, 4}));
    try {
        (void)parse_fire_log("{\"tick\":1}\n{\"tick\":2,\"fire_out\":1}\n", "fire.jsonl");
        FAIL();
    } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find("fire.jsonl:2:"), std::string::npos) << e.what();
    }
}

TEST(RunLogs, Delays) {
    EXPECT_EQ(parse_delays("2:3:0.5"), (std::vector<double>{2.0, 2.5, 3.0}));
    EXPECT_THROW((void)parse_delays("2:3"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("2:x:1"), std::invalid_argument);
    EXPECT_THROW((void)parse_delays("3:2:1"), std::invalid_argument);
}

TEST(RunLogs, ResultJsonRoundTrips) {
    RunMetrics m;
    m.seed = 9;
    m.robots = 21;
    m.imposed_delay = 10.0;
    m.milestones.t_a1 = {12.3, 4};
    m.failure = Failure::sync_not_ready;
    m.robot_times.push_back({4, true, false, false, 12.3, {}, {}, {}, {}});
    m.by_delay.push_back({2.5, false, true, {}});
    const JsonValue v = parse_json(to_json(m));
    EXPECT_EQ(v.find("seed")->integer, 9);
    EXPECT_EQ(v.find("robots")->integer, 21);
    EXPECT_DOUBLE_EQ(v.find("milestones")->find("t_a1")->number, 12.3);
    EXPECT_EQ(v.find("milestones")->find("t_s2")->kind, JsonValue::Kind::null);
    EXPECT_EQ(v.find("failure")->string, "sync_not_ready");
    EXPECT_EQ(v.find("success")->find("ground_truth")->kind, JsonValue::Kind::null);
    EXPECT_TRUE(v.find("per_robot")->array.at(0).find("in_r_async")->boolean);
    EXPECT_DOUBLE_EQ(v.find("by_delay")->array.at(0).find("delay")->number, 2.5);
    EXPECT_TRUE(v.find("by_delay")->array.at(0).find("ground_truth")->boolean);
}

TEST(RunLogs, ReadsEveryChangeOfTheShotView) {
    const std::string text =
        "{\"tick\":600,\"glbs\":[\"sync_ready\",\"in_r_sync\",\"extinguisher\"],\"ready_ms\":59800,\"trigger_ms\":69800}\n"
        "{\"tick\":605,\"glbs_lost\":[\"sync_ready\"]}\n"
        "{\"tick\":640,\"glbs\":[\"sync_ready\"],\"ready_ms\":64000,\"trigger_ms\":74000}\n"
        "{\"tick\":650,\"in\":2}\n";
    const RobotRecord r = parse_robot_events(text, 0, "node-0.jsonl");
    ASSERT_EQ(r.shot_views.size(), 3u);
    EXPECT_EQ(r.shot_views[0], (RobotRecord::ShotView{600, 59800, true}));
    EXPECT_EQ(r.shot_views[1], (RobotRecord::ShotView{605, std::nullopt, true}));
    EXPECT_EQ(r.shot_views[2], (RobotRecord::ShotView{640, 64000, true}));
    EXPECT_EQ(*r.ready_ms, 59800) << "the milestones keep the first ready";
}

} // namespace
} // namespace swarm::metrics
