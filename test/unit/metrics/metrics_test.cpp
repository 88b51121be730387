#include "run/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::metrics {
namespace {

// Robot k's address and a block hash made of one repeated hex digit.
std::string address(int k) { return std::string(38, 'a') + (k < 10 ? "0" : "") + std::to_string(k); }
std::string block(char digit) { return std::string(64, digit); }

const std::string switch_s = block('5');   // the final chain's switch block
const std::string ready_b = block('b');    // the final chain's ready block
const std::string final_head = block('f'); // every robot's final head

FinalFire final_fire()
{
    FinalFire f;
    f.switch_block = switch_s;
    f.ready_block = ready_b;
    f.ready_ms = 59800;
    f.trigger_ms = 69800;
    for (int k = 0; k < 7; ++k)
        f.r_async.push_back(address(k));
    for (int k = 0; k < 6; ++k)
        f.r_sync.push_back(address(k));
    for (int k = 0; k < 4; ++k)
        f.extinguishers.push_back(address(k));
    return f;
}

// A default successful run at tick 0.1 s, r_est 4, |R_sync| 6, |R_async| 7, 9 robots, every robot
// ending on one head; each test changes only what it is about.
RunInput successful_run()
{
    RunInput in;
    in.seed = 7;
    in.robots = 9;
    in.tick = 0.1;
    in.glbs.imposed_delay = 10.0;
    in.glbs.ready_on = ReadyOn::block; // the paper's: these records carry ready blocks, no held states
    for (int id = 0; id < 9; ++id) {
        RobotRecord r;
        r.id = id;
        r.final = FinalHead{40, final_head, 70, address(id), final_fire(), {}};
        if (id < 7) {
            r.confirm = 150 + id;
            r.switch_views = {{300 + 10 * id, switch_s}}; // robot 0 first (t_a2 30.0), robot 6 last (t_a3 36.0)
        } else {
            r.switch_views = {{390, switch_s}}; // not in R_async: never the last of it
        }
        if (id < 6) {
            r.arrival = 500 + 5 * id; // robot 5 sends the 6th (t_s1 52.5)
            r.ready_views = {
                {598 + (id == 0 ? 0 : 10 * id), ready_b}}; // robot 0 seals it (t_s2 59.8); 4th: robot 3 (t_s3 62.8)
        }
        if (id < 4)
            r.shot_views = {{r.ready_views[0].from, 59800, true}};
        in.records.push_back(r);
    }
    in.records[4].reports = {{130, {}}};
    in.records[2].reports = {{123, {}}}; // the first report: t_a1 12.3, robot 2
    in.fire = FireRecord{700, {0, 1, 2, 3}};
    return in;
}

// Robot `id` ends on another head (td, height, hash) whose fire is `fire`.
void other_final(RunInput& in, int id, std::uint64_t td, std::uint64_t height, const std::string& head,
                 std::optional<FinalFire> fire)
{
    in.records[static_cast<std::size_t>(id)].final = FinalHead{height, head, td, address(id), std::move(fire), {}};
}

std::string inconsistency(const RunInput& in)
{
    try {
        (void)compute_metrics(in);
    } catch (const InconsistentRun& e) {
        return e.what();
    }
    return "";
}

// A made-up report (issue 13, false_fire) made a fire of its own; unless the swarm acts on that
// one, the switch waited for none of it.
TEST(Metrics, TheFirstReportIsTheFirstOfTheFireTheSwarmActsOnNotAnEarlierLie)
{
    RunInput in = successful_run();
    const PlaceMm fire_at{1000, -200}, lie_at{-900, 700};
    for (RobotRecord& r : in.records)
        r.final->fire->location = fire_at;
    in.records[4].reports = {{130, PlaceMm{1300, -200}, false}};
    in.records[2].reports = {{123, PlaceMm{1000, 500}, true}};                     // a lie, the first report
    in.records[7].reports = {{0, lie_at, true}, {140, PlaceMm{990, -210}, false}}; // a lie, then its own sighting
    RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a1.time, 13.0);
    EXPECT_EQ(*m.milestones.t_a1.robot, 4);
    EXPECT_NEAR(*m.a_glbs_time, 36.0 - 13.0, 1e-9);
    EXPECT_EQ(m.final_chain.fire_made_up, false);

    in.records[4].reports.clear();
    m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a1.time, 14.0) << "robot 7's own sighting, not its lie at 0";
    EXPECT_EQ(*m.milestones.t_a1.robot, 7);
    EXPECT_DOUBLE_EQ(*m.robot_times[7].report, 0.0) << "per robot: its first report, whatever it was";

    // The swarm acts on the fire robot 7's lie created: the lie is t_a1.
    for (RobotRecord& r : in.records)
        r.final->fire->location = lie_at;
    m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a1.time, 0.0);
    EXPECT_EQ(*m.milestones.t_a1.robot, 7);
    EXPECT_EQ(m.final_chain.fire_made_up, true);

    // The final chain acts on no fire: no lie is its first report.
    for (RobotRecord& r : in.records) {
        r.final->fire.reset();
        r.switch_views.clear();
        r.ready_views.clear();
        r.shot_views.clear();
    }
    m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a1.time, 14.0);
    EXPECT_FALSE(m.final_chain.fire_made_up.has_value());
}

TEST(Metrics, ALogWithoutPlacesHasItsFirstReportOfAllAsT_a1)
{
    RunInput in = successful_run();
    in.records[2].reports = {{123, {}, true}}; // made up, in a log from before report_at
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a1.time, 12.3);
    EXPECT_FALSE(m.final_chain.fire_made_up.has_value());
}

TEST(Metrics, EveryMilestoneByItsDefinitionAndInOrder)
{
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
    EXPECT_DOUBLE_EQ(*ms.t_s2.time, 59.8);
    EXPECT_EQ(*ms.t_s2.robot, 0);
    EXPECT_DOUBLE_EQ(*ms.t_s3.time, 62.8);
    EXPECT_EQ(*ms.t_s3.robot, 3);
    EXPECT_DOUBLE_EQ(*ms.trigger, 69.8);

    EXPECT_NEAR(*m.a_glbs_time, 36.0 - 12.3, 1e-9);
    EXPECT_NEAR(*m.navigation_time, 52.5 - 30.0, 1e-9);
    EXPECT_NEAR(*m.dissemination_time, 7.3, 1e-9);
    EXPECT_NEAR(*m.s_glbs_time, 17.3, 1e-9);
    EXPECT_TRUE(m.criterion);
    EXPECT_TRUE(*m.ground_truth);
    EXPECT_EQ(m.failure, Failure::none);
    ASSERT_EQ(m.robot_times.size(), 9u);
    EXPECT_DOUBLE_EQ(*m.robot_times[8].async_switched, 39.0);
    EXPECT_FALSE(m.robot_times[8].sync_ready.has_value());
    EXPECT_DOUBLE_EQ(*m.robot_times[2].report, 12.3);
    EXPECT_EQ(*m.robot_times[4].address, address(4));

    EXPECT_EQ(m.final_chain.head, final_head);
    EXPECT_EQ(m.final_chain.holders, 9);
    EXPECT_EQ(m.final_chain.robot, 0);
    EXPECT_EQ(*m.final_chain.ready_block, ready_b);
    EXPECT_DOUBLE_EQ(*m.final_chain.ready, 59.8);
}

TEST(Metrics, MembershipComesFromTheFinalChainsLists)
{
    const RunMetrics m = compute_metrics(successful_run());
    for (const RobotTimes& t : m.robot_times) {
        EXPECT_EQ(t.in_r_async, t.id < 7) << t.id;
        EXPECT_EQ(t.in_r_sync, t.id < 6) << t.id;
        EXPECT_EQ(t.extinguisher, t.id < 4) << t.id;
    }
}

TEST(Metrics, SyncMilestonesCountOnlyRSyncMembers)
{
    RunInput in = successful_run();
    in.records[8].arrival = 900;                  // not in R_sync: not the |R_sync|-th arrival
    in.records[7].ready_views = {{599, ready_b}}; // not in R_sync: does not make r_est holders sooner
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s1.time, 52.5);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s3.time, 62.8);
}

// Issue 8: the old metrics took the first sync_ready on any fork.
TEST(Metrics, AnAbandonedForksReadyBlockCountsNeitherForTs2NorForTs3)
{
    RunInput in = successful_run();
    const std::string abandoned = block('2');
    // Robot 8 sealed a ready block of its own at 28.0 s (before t_s1), and members 0-3 held it
    // from 55.0 s; a reorg took it away at 59.0 s, before they held the final one.
    in.records[8].ready_views = {{280, abandoned}, {590, std::nullopt}};
    for (int id = 0; id < 4; ++id) {
        auto& views = in.records[static_cast<std::size_t>(id)].ready_views;
        views.insert(views.begin(), {{550 + id, abandoned}, {590, std::nullopt}});
    }
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s2.time, 59.8);
    EXPECT_EQ(*m.milestones.t_s2.robot, 0);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s3.time, 62.8);
    EXPECT_DOUBLE_EQ(*m.robot_times[0].sync_ready, 59.8);
    EXPECT_FALSE(m.robot_times[8].sync_ready.has_value());
}

TEST(Metrics, SwitchMilestonesFollowTheFinalSwitchBlock)
{
    RunInput in = successful_run();
    const std::string abandoned = block('1');
    // Robot 8 (not in R_async) held an abandoned switch block from 20.0 s; member 6 held it from
    // 31.0 s and the final one only from 42.0 s.
    in.records[8].switch_views = {{200, abandoned}, {390, switch_s}};
    in.records[6].switch_views = {{310, abandoned}, {420, switch_s}};
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a2.time, 30.0);
    EXPECT_EQ(*m.milestones.t_a2.robot, 0);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a3.time, 42.0);
    EXPECT_EQ(*m.milestones.t_a3.robot, 6);
    EXPECT_DOUBLE_EQ(*m.robot_times[6].async_switched, 42.0);
}

TEST(Metrics, AFinalChainWithoutTheSwitchFailsEvenIfAForkHadIt)
{
    RunInput in = successful_run();
    for (RobotRecord& r : in.records) {
        r.final->fire = FinalFire{};
        r.final->fire->r_async = {address(0), address(1)}; // confirmations so far: not R_async
        r.ready_views.clear();
    }
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::async_not_switched);
    EXPECT_FALSE(m.milestones.t_a2.time.has_value()) << "the switch views name a block the final chain lacks";
    EXPECT_FALSE(m.milestones.t_a3.time.has_value());
    EXPECT_FALSE(m.milestones.t_s1.time.has_value());
    EXPECT_FALSE(m.robot_times[0].in_r_async);
}

TEST(Metrics, TheFinalChainIsTheBestFinalHeadByTotalDifficultyThenHeightThenHash)
{
    FinalHead a{40, block('c'), 70, address(0), std::nullopt, {}};
    FinalHead b = a;
    b.td = 71;
    EXPECT_TRUE(better_head(b, a)) << "the higher td";
    b = a;
    b.height = 39;
    EXPECT_TRUE(better_head(b, a)) << "the lower height";
    b = a;
    b.head = block('a');
    EXPECT_TRUE(better_head(b, a)) << "the lower hash";
    EXPECT_FALSE(better_head(a, b));

    // Robot 8 ends on a fork with one more in-turn block, whose ready block is another one.
    RunInput in = successful_run();
    FinalFire other = final_fire();
    other.ready_block = block('d');
    other.ready_ms = 61000;
    other.trigger_ms = 71000;
    in.records[8].ready_views = {{610, block('d')}};
    other_final(in, 8, 71, 41, block('e'), other);
    RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.final_chain.head, block('e'));
    EXPECT_EQ(m.final_chain.robot, 8);
    EXPECT_EQ(m.final_chain.holders, 1);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s2.time, 61.0);
    EXPECT_EQ(*m.milestones.t_s2.robot, 8);
    EXPECT_FALSE(m.milestones.t_s3.time.has_value()) << "no member of R_sync holds that block";

    // Same td: the lower height wins; same height: the lower hash.
    other_final(in, 8, 70, 41, block('e'), other);
    EXPECT_EQ(compute_metrics(in).final_chain.head, final_head);
    other_final(in, 8, 70, 39, block('e'), other);
    EXPECT_EQ(compute_metrics(in).final_chain.head, block('e'));
    other_final(in, 8, 70, 40, block('e'), other);
    EXPECT_EQ(compute_metrics(in).final_chain.head, block('e'));
    other_final(in, 8, 70, 40, block('0'), other);
    m = compute_metrics(in);
    EXPECT_EQ(m.final_chain.head, block('0'));
    EXPECT_EQ(m.final_chain.robot, 8);
}

TEST(Metrics, HowManyRobotsEndOnTheFinalChainOrAgreeWithIt)
{
    RunInput in = successful_run();
    FinalFire unready = final_fire();
    unready.ready_block.reset();
    unready.ready_ms.reset();
    unready.trigger_ms.reset();
    unready.r_sync.clear();
    unready.extinguishers.clear();
    other_final(in, 7, 68, 39, block('c'), final_fire()); // behind, on the same blocks
    other_final(in, 8, 66, 38, block('d'), unready);      // behind, not ready yet
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.final_chain.holders, 7);
    EXPECT_EQ(m.final_chain.agreeing, 8);
}

// The fire can go out on a fork's ready block, and the chain that wins can have another one: the
// ground truth says yes, the criterion (on the final chain) may say no; the result says which.
TEST(Metrics, WhetherTheShotCameFromTheFinalChain)
{
    RunInput in = successful_run();
    in.fire = FireRecord{700, {0, 1, 2, 3}};
    EXPECT_TRUE(*compute_metrics(in).shot_on_final_chain);
    // Robot 2 held another ready block when it shot, and got the final one only later.
    in.records[2].ready_views = {{560, block('2')}, {720, ready_b}};
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(*m.shot_on_final_chain);
    EXPECT_TRUE(*m.ground_truth);
    in.fire = FireRecord{};
    EXPECT_FALSE(compute_metrics(in).shot_on_final_chain.has_value()) << "the fire did not go out";
}

TEST(Metrics, ImpossibleOrdersAreErrorsNamingBothMilestones)
{
    EXPECT_EQ(inconsistency(successful_run()), "");

    RunInput in = successful_run();
    in.records[5].arrival = 700; // the last R_sync arrival after the ready block that holds it
    std::string e = inconsistency(in);
    EXPECT_NE(e.find("t_s2 = 59.8 s (robot 0) is before t_s1 = 70.0 s (robot 5)"), std::string::npos) << e;

    in = successful_run();
    in.records[0].ready_views = {{597, ready_b}}; // held before its sealer made it (59.8 s)
    e = inconsistency(in);
    EXPECT_NE(e.find("t_s2 = 59.7 s (robot 0) is before the ready block's timestamp (59.800 s)"), std::string::npos)
        << e;

    in = successful_run();
    for (RobotRecord& r : in.records)
        r.switch_views = {{650, switch_s}}; // the switch after the ready block
    e = inconsistency(in);
    EXPECT_NE(e.find("t_s2 = 59.8 s (robot 0) is before t_a2 = 65.0 s"), std::string::npos) << e;

    in = successful_run();
    in.records[2].reports = {{400, {}}}; // the first report after the switch
    in.records[4].reports.clear();
    e = inconsistency(in);
    EXPECT_NE(e.find("t_a2 = 30.0 s (robot 0) is before t_a1 = 40.0 s (robot 2)"), std::string::npos) << e;

    in = successful_run();
    for (RobotRecord& r : in.records)
        r.final->fire->ready_ms = 52000; // sealed before the last arrival it holds
    e = inconsistency(in);
    EXPECT_NE(e.find("ready block's timestamp (52.000 s) is before t_s1 = 52.5 s"), std::string::npos) << e;
}

TEST(Metrics, PossibleOrdersAreResults)
{
    RunInput in = successful_run();
    // Arrivals sent on a fork's switch before every member held the final one (t_s1 < t_a3),
    // and the ready block held before the last member switched (t_s2 < t_a3).
    in.records[6].switch_views = {{610, switch_s}};
    const RunMetrics m = compute_metrics(in);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a3.time, 61.0);
    EXPECT_LT(*m.milestones.t_s1.time, *m.milestones.t_a3.time);
    EXPECT_LT(*m.milestones.t_s2.time, *m.milestones.t_a3.time);
}

TEST(Metrics, AFinalChainThatDoesNotFitTheConfigOrTheLogsIsAnError)
{
    RunInput in = successful_run();
    for (RobotRecord& r : in.records)
        r.final->fire->r_async.pop_back();
    EXPECT_NE(inconsistency(in).find("R_async has 6 members, the config says 7"), std::string::npos);

    in = successful_run();
    for (RobotRecord& r : in.records)
        r.final->fire->r_async[6] = std::string(40, '9');
    EXPECT_NE(inconsistency(in).find("no robot's final line gives"), std::string::npos) << inconsistency(in);

    in = successful_run();
    in.records[3].arrival.reset();
    EXPECT_NE(inconsistency(in).find("robot 3 is in the final R_sync but its log has no confirm_arrival"),
              std::string::npos);

    in = successful_run();
    in.records[8].final->address = address(7);
    EXPECT_NE(inconsistency(in).find("robots 7 and 8 give the same address"), std::string::npos);

    in = successful_run();
    for (RobotRecord& r : in.records)
        r.final.reset();
    EXPECT_NE(inconsistency(in).find("no robot's event log has a final line"), std::string::npos);
}

TEST(Metrics, ARobotThatDidNotFinishIsAnUnknownMember)
{
    RunInput in = successful_run();
    in.records[6].final.reset(); // killed: its address is unknown, its events still count
    RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.robot_times[6].in_r_async) << "unknown, not named";
    EXPECT_FALSE(m.milestones.t_a3.time.has_value()) << "a member's time is unknown";
    EXPECT_EQ(m.failure, Failure::async_not_switched);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s3.time, 62.8);
    EXPECT_EQ(m.final_chain.holders, 8);

    in.records[5].final.reset(); // two unknown addresses need two robots that did not finish
    for (RobotRecord& r : in.records)
        if (r.final)
            r.final->fire->r_async[0] = std::string(40, '9');
    EXPECT_NE(inconsistency(in).find("3 address(es) that no robot's final line gives, but only 2"), std::string::npos)
        << inconsistency(in);
}

TEST(Metrics, CriterionHoldsExactlyAtItsBoundary)
{
    RunInput in = successful_run();
    in.glbs.imposed_delay = 3.0; // t_s3 − t_s2 = 3.0 s
    EXPECT_TRUE(compute_metrics(in).criterion);
    in.glbs.imposed_delay = 2.9;
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.criterion);
    EXPECT_EQ(m.failure, Failure::s_glbs_missed);
}

TEST(Metrics, DelaySweepShortFailsLongSucceeds)
{
    RunInput in = successful_run();
    in.delays = {2.0, 2.9, 3.0, 30.0};
    // ready 59.8 s; extinguishers hold it from 59.8, 60.8, 61.8, 62.8 s.
    const RunMetrics m = compute_metrics(in);
    ASSERT_EQ(m.by_delay.size(), 4u);
    EXPECT_FALSE(m.by_delay[0].criterion);
    EXPECT_FALSE(m.by_delay[0].ground_truth); // trigger 61.8: robot 3 shoots later, at 62.8
    EXPECT_FALSE(m.by_delay[1].ground_truth); // trigger 62.7
    EXPECT_TRUE(m.by_delay[3].criterion);
    EXPECT_TRUE(m.by_delay[3].ground_truth);
    EXPECT_NEAR(*m.by_delay[3].s_glbs_time, 37.3, 1e-9);
    // trigger 62.8: all four shoot at tick 628; the criterion holds at 3.0 too.
    EXPECT_TRUE(m.by_delay[2].criterion);
    EXPECT_TRUE(m.by_delay[2].ground_truth);
}

TEST(Metrics, GroundTruthBoundaryIsTheLastExtinguishersTick)
{
    RunInput in = successful_run();
    in.records[3].shot_views = {{630, 59800, true}}; // robot 3 learns of it at 63.0 s
    in.delays = {3.1, 3.2, 3.3};
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.by_delay[0].ground_truth); // trigger 62.9 s
    EXPECT_TRUE(m.by_delay[1].ground_truth);  // 63.0 s: all four shoot at tick 630
    EXPECT_TRUE(m.by_delay[2].ground_truth);
}

TEST(Metrics, WithAShotWindowTheSweepCountsShotsWithinItAsTogether)
{
    RunInput in = successful_run();
    in.delays = {2.9};
    ASSERT_FALSE(compute_metrics(in).by_delay[0].ground_truth) << "robot 3 shoots at 62.8 s, the others at 62.7 s";
    in.shot_window = 0.1;
    EXPECT_TRUE(compute_metrics(in).by_delay[0].ground_truth);
}

TEST(Metrics, AnotherTriggerIsJudgedByItsShotsNotByADelay)
{
    RunInput in = successful_run();
    in.glbs.trigger = TriggerKind::local;
    in.delays = {2.0, 30.0};
    // Every shooter's first water-on; robot 5 shoots late, once a reorg made it an extinguisher.
    in.fire->first_water = {{0, 640}, {1, 640}, {2, 640}, {3, 640}, {5, 700}};
    RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.trigger, "local");
    EXPECT_TRUE(m.by_delay.empty()) << "no Δt to replay";
    EXPECT_FALSE(m.milestones.trigger) << "ready + Δt means nothing to it";
    EXPECT_EQ(m.shooters, 5);
    EXPECT_NEAR(*m.shot_spread, 0.0, 1e-9) << "the first R_est shots";
    EXPECT_TRUE(m.criterion) << "the first four in one tick";
    EXPECT_NEAR(*m.s_glbs_time, 64.0 - 52.5, 1e-9) << "t_s1 to the first switch";
    EXPECT_EQ(m.failure, Failure::none);

    in.fire->first_water[2] = 643;
    m = compute_metrics(in);
    EXPECT_NEAR(*m.shot_spread, 0.3, 1e-9);
    EXPECT_FALSE(m.criterion);
    EXPECT_EQ(m.failure, Failure::s_glbs_missed);
    in.shot_window = 0.3;
    EXPECT_TRUE(compute_metrics(in).criterion) << "within the world's shot window";

    in.fire->first_water = {{0, 500}, {1, 500}, {2, 500}, {3, 500}};
    EXPECT_FALSE(compute_metrics(in).s_glbs_time) << "a shot before the final chain's t_s1 came from a fork";

    in.fire->first_water = {{0, 640}, {1, 640}, {3, 640}};
    m = compute_metrics(in);
    EXPECT_EQ(m.shooters, 3);
    EXPECT_FALSE(m.shot_spread) << "fewer than R_est shot";
    EXPECT_FALSE(m.criterion);
}

TEST(Metrics, TheSweepFollowsEachRobotsViewThroughReorgs)
{
    RunInput in = successful_run();
    in.delays = {3.2};
    ASSERT_TRUE(compute_metrics(in).by_delay[0].ground_truth);
    // Robot 0's ready block is reorganised away at 60.5 s; another (stamped 64.0 s) is ready from
    // 64.0 s. With Δt = 3.2 s it shoots at 67.2 s, alone: no synchronous shot. The sweep replays
    // what the head said, on whatever fork: that is what the controller acted on.
    in.records[0].shot_views = {{598, 59800, true}, {605, std::nullopt, true}, {640, 64000, true}};
    EXPECT_FALSE(compute_metrics(in).by_delay[0].ground_truth);
}

TEST(Metrics, TriggerTickIsTheFirstTickReachingTheTriggerTime)
{
    EXPECT_EQ(trigger_tick(59800, 3.2, 0.1), 630);
    EXPECT_EQ(trigger_tick(59850, 3.2, 0.1), 631);
    EXPECT_EQ(trigger_tick(0, 2.1, 0.1), 21);
}

TEST(Metrics, DefaultDelaysAreTable1)
{
    const std::vector<double> d = default_delays();
    ASSERT_EQ(d.size(), 281u);
    EXPECT_DOUBLE_EQ(d.front(), 2.0);
    EXPECT_DOUBLE_EQ(d[1], 2.1);
    EXPECT_DOUBLE_EQ(d.back(), 30.0);
}

TEST(Metrics, FireNotFound)
{
    RunInput in = successful_run();
    for (int id = 0; id < 9; ++id) {
        RobotRecord& r = in.records[static_cast<std::size_t>(id)];
        r = RobotRecord{};
        r.id = id;
        r.final = FinalHead{3, final_head, 5, address(id), std::nullopt, {}};
    }
    in.fire = FireRecord{};
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::fire_not_found);
    EXPECT_FALSE(m.milestones.t_a1.time.has_value());
    EXPECT_FALSE(m.a_glbs_time.has_value());
    EXPECT_FALSE(m.criterion);
    EXPECT_FALSE(*m.ground_truth);
}

TEST(Metrics, TooFewRobots)
{
    RunInput in = successful_run();
    in.robots = 6; // < |R_async| = 7
    EXPECT_EQ(compute_metrics(in).failure, Failure::too_few_robots);
}

TEST(Metrics, AsyncNotSwitchedWhenAMemberNeverSwitches)
{
    RunInput in = successful_run();
    in.records[6].switch_views.clear();
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::async_not_switched);
    EXPECT_FALSE(m.milestones.t_a3.time.has_value());
    EXPECT_DOUBLE_EQ(*m.milestones.t_a2.time, 30.0);
}

TEST(Metrics, SyncNotReadyWhenTheFinalChainHasNoReadyBlock)
{
    RunInput in = successful_run();
    for (RobotRecord& r : in.records) {
        FinalFire& f = *r.final->fire;
        f.ready_block.reset();
        f.ready_ms.reset();
        f.trigger_ms.reset();
        f.r_sync.clear();
        f.extinguishers.clear();
    }
    // An abandoned fork's ready block stays in the views: it does not count.
    in.fire = FireRecord{};
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::sync_not_ready);
    EXPECT_FALSE(m.milestones.t_s2.time.has_value());
    EXPECT_FALSE(m.milestones.t_s3.time.has_value());
    EXPECT_FALSE(m.milestones.t_s1.time.has_value()) << "R_sync exists only with the ready block";
    EXPECT_FALSE(m.dissemination_time.has_value());
    EXPECT_FALSE(m.milestones.trigger.has_value());
    EXPECT_FALSE(m.robot_times[0].in_r_sync);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a3.time, 36.0);
}

TEST(Metrics, FailureNames)
{
    EXPECT_EQ(failure_name(Failure::s_glbs_missed), "s_glbs_missed");
    EXPECT_EQ(failure_name(Failure::too_few_robots), "too_few_robots");
}

} // namespace
} // namespace swarm::metrics
