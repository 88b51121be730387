#include "world/metrics/metrics.hpp"

#include <gtest/gtest.h>

namespace swarm::metrics {
namespace {

// A default successful run at tick 0.1 s, r_est 4, |R_sync| 6, |R_async| 7, 9 robots; each test
// changes only what it is about.
RunInput successful_run() {
    RunInput in;
    in.seed = 7;
    in.robots = 9;
    in.tick = 0.1;
    in.glbs.imposed_delay = 10.0;
    for (int id = 0; id < 9; ++id) {
        RobotRecord r;
        r.id = id;
        if (id < 7) {
            r.in_r_async = true;
            r.confirm = 150 + id;
            r.async_switched = 300 + 10 * id; // robot 0 first (t_a2 30.0), robot 6 last (t_a3 36.0)
        }
        if (id < 6) {
            r.in_r_sync = true;
            r.arrival = 500 + 5 * id; // robot 5 sends the 6th (t_s1 52.5)
            r.sync_ready = 600 + 10 * id; // robot 0 first (t_s2 60.0); 4th: robot 3 (t_s3 63.0)
        }
        if (id < 4) {
            r.extinguisher = true;
            r.shot_views = {{*r.sync_ready, 59800, true}};
        }
        if (id == 0) r.ready_ms = 59800;
        if (id == 0) r.trigger_ms = 69800;
        in.records.push_back(r);
    }
    in.records[4].report = 130;
    in.records[2].report = 123; // the first report: t_a1 12.3, robot 2
    in.fire = FireRecord{700, {0, 1, 2, 3}};
    return in;
}

TEST(Metrics, EveryMilestoneByItsDefinitionAndInOrder) {
    const RunMetrics m = compute_metrics(successful_run());
    const Milestones& ms = m.milestones;
    EXPECT_DOUBLE_EQ(*ms.t_a1.time, 12.3);
    EXPECT_EQ(*ms.t_a1.robot, 2);
    EXPECT_DOUBLE_EQ(*ms.t_a2.time, 30.0);
    EXPECT_EQ(*ms.t_a2.robot, 0);
    EXPECT_DOUBLE_EQ(*ms.t_a3.time, 36.0);
    EXPECT_EQ(*ms.t_a3.robot, 6);
    EXPECT_DOUBLE_EQ(*ms.t_s1.time, 52.5);
    EXPECT_EQ(*ms.t_s1.robot, 5);
    EXPECT_DOUBLE_EQ(*ms.t_s2.time, 60.0);
    EXPECT_EQ(*ms.t_s2.robot, 0);
    EXPECT_DOUBLE_EQ(*ms.t_s3.time, 63.0);
    EXPECT_EQ(*ms.t_s3.robot, 3);
    EXPECT_DOUBLE_EQ(*ms.trigger, 69.8);
    EXPECT_LE(*ms.t_a1.time, *ms.t_a2.time);
    EXPECT_LE(*ms.t_a2.time, *ms.t_a3.time);
    EXPECT_LE(*ms.t_a3.time, *ms.t_s1.time);
    EXPECT_LE(*ms.t_s1.time, *ms.t_s2.time);
    EXPECT_LE(*ms.t_s2.time, *ms.t_s3.time);

    EXPECT_NEAR(*m.a_glbs_time, 36.0 - 12.3, 1e-9);
    EXPECT_NEAR(*m.navigation_time, 52.5 - 30.0, 1e-9);
    EXPECT_NEAR(*m.dissemination_time, 7.5, 1e-9);
    EXPECT_NEAR(*m.s_glbs_time, 17.5, 1e-9);
    EXPECT_TRUE(m.criterion);
    EXPECT_TRUE(*m.ground_truth);
    EXPECT_EQ(m.failure, Failure::none);
    ASSERT_EQ(m.robot_times.size(), 9u);
    EXPECT_FALSE(m.robot_times[8].async_switched.has_value());
    EXPECT_DOUBLE_EQ(*m.robot_times[2].report, 12.3);
}

TEST(Metrics, SyncMilestonesCountOnlyRSyncMembers) {
    RunInput in = successful_run();
    in.records[8].arrival = 900;    // not in R_sync: not the |R_sync|-th arrival
    in.records[7].sync_ready = 601; // not in R_sync: does not make r_est holders sooner
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s1.time, 52.5);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s3.time, 63.0);
}

TEST(Metrics, CriterionHoldsExactlyAtItsBoundary) {
    RunInput in = successful_run();
    in.glbs.imposed_delay = 3.0; // t_s3 − t_s2 = 3.0 s
    EXPECT_TRUE(compute_metrics(in).criterion);
    in.glbs.imposed_delay = 2.9;
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.criterion);
    EXPECT_EQ(m.failure, Failure::s_glbs_missed);
}

TEST(Metrics, DelaySweepShortFailsLongSucceeds) {
    RunInput in = successful_run();
    in.delays = {2.0, 2.9, 3.0, 30.0};
    // ready 59.8 s; extinguishers hold it from 60.0, 61.0, 62.0, 63.0 s.
    const RunMetrics m = compute_metrics(in);
    ASSERT_EQ(m.by_delay.size(), 4u);
    EXPECT_FALSE(m.by_delay[0].criterion);
    EXPECT_FALSE(m.by_delay[0].ground_truth); // trigger 61.8: robot 3 shoots later, at 63.0
    EXPECT_FALSE(m.by_delay[1].ground_truth); // trigger 62.7
    EXPECT_TRUE(m.by_delay[3].criterion);
    EXPECT_TRUE(m.by_delay[3].ground_truth);
    EXPECT_NEAR(*m.by_delay[3].s_glbs_time, 37.5, 1e-9);
    // trigger 62.8 < 63.0: the criterion (measured from t_s2) holds at 3.0 but robot 3 is late.
    EXPECT_TRUE(m.by_delay[2].criterion);
    EXPECT_FALSE(m.by_delay[2].ground_truth);
}

TEST(Metrics, GroundTruthBoundaryIsTheLastExtinguishersTick) {
    RunInput in = successful_run();
    in.delays = {3.1, 3.2, 3.3};
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.by_delay[0].ground_truth); // trigger 62.9 s
    EXPECT_TRUE(m.by_delay[1].ground_truth);  // 63.0 s: all four shoot at tick 630
    EXPECT_TRUE(m.by_delay[2].ground_truth);
}

TEST(Metrics, TheSweepFollowsEachRobotsViewThroughReorgs) {
    RunInput in = successful_run();
    in.delays = {3.2};
    ASSERT_TRUE(compute_metrics(in).by_delay[0].ground_truth);
    // Robot 0's ready block is reorganised away at 60.5 s; another (stamped 64.0 s) is ready from
    // 64.0 s. With Δt = 3.2 s it shoots at 67.2 s, alone: no synchronous shot.
    in.records[0].shot_views = {{600, 59800, true}, {605, std::nullopt, true}, {640, 64000, true}};
    EXPECT_FALSE(compute_metrics(in).by_delay[0].ground_truth);
}

TEST(Metrics, TriggerTickIsTheFirstTickReachingTheTriggerTime) {
    EXPECT_EQ(trigger_tick(59800, 3.2, 0.1), 630);
    EXPECT_EQ(trigger_tick(59850, 3.2, 0.1), 631);
    EXPECT_EQ(trigger_tick(0, 2.1, 0.1), 21);
}

TEST(Metrics, DefaultDelaysAreTable1) {
    const std::vector<double> d = default_delays();
    ASSERT_EQ(d.size(), 281u);
    EXPECT_DOUBLE_EQ(d.front(), 2.0);
    EXPECT_DOUBLE_EQ(d[1], 2.1);
    EXPECT_DOUBLE_EQ(d.back(), 30.0);
}

TEST(Metrics, FireNotFound) {
    RunInput in = successful_run();
    for (RobotRecord& r : in.records) r = RobotRecord{r.id, {}, {}, {}, {}, {}, false, false, false, {}, {}, {}};
    in.fire = FireRecord{};
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::fire_not_found);
    EXPECT_FALSE(m.milestones.t_a1.time.has_value());
    EXPECT_FALSE(m.a_glbs_time.has_value());
    EXPECT_FALSE(m.criterion);
    EXPECT_FALSE(*m.ground_truth);
}

TEST(Metrics, TooFewRobots) {
    RunInput in = successful_run();
    in.robots = 6; // < |R_async| = 7
    EXPECT_EQ(compute_metrics(in).failure, Failure::too_few_robots);
}

TEST(Metrics, AsyncNotSwitchedWhenAMemberNeverSwitches) {
    RunInput in = successful_run();
    in.records[6].async_switched.reset();
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::async_not_switched);
    EXPECT_FALSE(m.milestones.t_a3.time.has_value());
    EXPECT_DOUBLE_EQ(*m.milestones.t_a2.time, 30.0);
}

TEST(Metrics, SyncNotReady) {
    RunInput in = successful_run();
    for (RobotRecord& r : in.records) r.sync_ready.reset();
    in.fire = FireRecord{};
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::sync_not_ready);
    EXPECT_FALSE(m.milestones.t_s2.time.has_value());
    EXPECT_FALSE(m.milestones.t_s3.time.has_value());
    EXPECT_FALSE(m.dissemination_time.has_value());
    EXPECT_DOUBLE_EQ(*m.milestones.t_s1.time, 52.5);
}

TEST(Metrics, FailureNames) {
    EXPECT_EQ(failure_name(Failure::s_glbs_missed), "s_glbs_missed");
    EXPECT_EQ(failure_name(Failure::too_few_robots), "too_few_robots");
}

} // namespace
} // namespace swarm::metrics
