#include "node/controller/controller.hpp"
#include "test/unit/controller/script.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::controller {
namespace {

using namespace test;

// --- reporting -------------------------------------------------------------------------------

TEST(FireFsm, ReportsAFireOnceAtItsOwnPosition)
{
    Script s;
    const Pose pose{1.2, -0.5, 0.3};
    const auto out = s.step(GlbsView{}, edge, pose);
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0].kind, Kind::report_fire);
    EXPECT_EQ(out.requests[0].location, pose.position());
    // Its report waits in its pool, and it keeps seeing the fire: no second report.
    s.run(100, pending(GlbsView{}), black);
    EXPECT_EQ(s.requests().size(), 1u);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
}

TEST(FireFsm, DoesNotReportOnWhiteGround)
{
    Script s;
    s.run(100, GlbsView{}, Ground{0.5, 0.9, 1.0}); // 0.5 is not below the threshold
    EXPECT_TRUE(s.requests().empty());
}

TEST(FireFsm, DoesNotReportAFireItsChainAlreadyKnows)
{
    Script s;
    s.run(50, fire_known(true), black);
    EXPECT_TRUE(s.requests().empty());
    Script t;
    t.step(fire_known(false), black);
    t.run(100, pending(fire_known(false)), black);
    EXPECT_EQ(t.count(Kind::report_fire), 0u);
    EXPECT_EQ(t.count(Kind::confirm_fire), 1u);
}

// --- confirming ------------------------------------------------------------------------------

TEST(FireFsm, ConfirmsAFireItsChainKnowsOnceWhileItsTransactionWaits)
{
    Script s;
    s.run(10, GlbsView{});
    const auto out = s.step(fire_known(false));
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0], (ChainRequest{Kind::confirm_fire, Vec2{0.0, 0.0}, fire_id}));
    // The confirmation waits in its pool: it must not send it again.
    s.run(200, pending(fire_known(false)));
    EXPECT_EQ(s.requests().size(), 1u);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
}

TEST(FireFsm, AReporterNeverConfirms)
{
    Script s;
    s.step(GlbsView{}, black);
    s.run(100, fire_known(true), black);
    EXPECT_EQ(s.count(Kind::confirm_fire), 0u);
    // Another robot's report reached its chain first: its own report, waiting in its pool,
    // confirms that fire once mined (the contract joins reports of the same fire), so no
    // separate confirmation.
    Script t;
    t.step(GlbsView{}, black);
    auto view = fire_known(false);
    view.report_pending = true;
    t.run(100, view);
    EXPECT_EQ(t.requests().size(), 1u);
    EXPECT_EQ(t.count(Kind::report_fire), 1u);
}

TEST(FireFsm, KeepsExploringWhileTheSwitchIsOff)
{
    // Exploring is exactly the random walk, with the controller's own stream.
    ScenarioConfig config;
    config.seed = 9;
    Script s(5, config);
    RandomWalk walk(RandomWalk::params_from(config), Rng(config.seed, rng_stream::controller_base + 5));
    for (int k = 0; k < 300; ++k) {
        const auto out = s.step(k < 100 ? GlbsView{} : fire_known(k >= 110));
        const auto w = walk.step(Proximity{});
        EXPECT_EQ(out.actuation, (Actuation{w.left, w.right, false, Behaviour::detect_fire})) << k;
    }
}

// --- the A-GLBS switch -----------------------------------------------------------------------

TEST(FireFsm, OutsideRAsyncKeepsExploringAndDoesNotConfirmAfterTheSwitch)
{
    // It learns of the fire only after the switch: a confirmation would revert
    // (switch_already_on), so it sends none.
    Script s;
    auto view = switched(false);
    view.confirmed = false;
    s.run(500, view);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
    EXPECT_TRUE(s.requests().empty());
}

TEST(FireFsm, InRAsyncNavigatesTowardsTheFire)
{
    for (const double y : {0.5, -0.5}) {
        Script s;
        s.run(20, fire_known());
        auto view = switched();
        view.fire_location = Vec2{1.0, y};
        const auto out = s.step(view, white, Pose{0.0, 0.0, 0.0});
        EXPECT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
        EXPECT_EQ(out.actuation.behaviour, Behaviour::navigate_to_fire);
        EXPECT_FALSE(out.actuation.water);
        // Fire on the left: the right wheel is faster (and the other way round).
        if (y > 0)
            EXPECT_GT(out.actuation.right_speed, out.actuation.left_speed);
        else
            EXPECT_GT(out.actuation.left_speed, out.actuation.right_speed);
    }
}

TEST(FireFsm, NavigationGetsToTheReportedPointThenSearchesAroundIt)
{
    const ScenarioConfig config;
    Controller c(config, 0);
    const auto view = switched();
    Pose p{-1.0, -1.0, 2.5};
    double closest = 1e9;
    double farthest_after = 0.0;
    for (Tick k = 0; k < 1200; ++k) {
        SensorReadings s;
        s.tick = k;
        s.pose = p;
        s.ground = white;
        const auto a = c.step(s, view).actuation;
        ASSERT_EQ(a.behaviour, Behaviour::navigate_to_fire);
        // Differential drive over one tick.
        const double v = (a.left_speed + a.right_speed) / 2.0;
        const double omega = (a.right_speed - a.left_speed) / config.robot.wheel_base;
        p.theta = wrap_angle(p.theta + omega * config.clock.tick);
        p.x += v * std::cos(p.theta) * config.clock.tick;
        p.y += v * std::sin(p.theta) * config.clock.tick;
        const double distance = (p.position() - view.fire_location).norm();
        closest = std::min(closest, distance);
        if (closest < 0.1)
            farthest_after = std::max(farthest_after, distance);
    }
    EXPECT_LT(closest, c.params().navigate.search_start);
    // No patch under it: it searches around the point, and only there.
    EXPECT_GT(farthest_after, 0.2);
    EXPECT_LT(farthest_after, c.params().navigate.search_radius + 0.1);
}

// --- arrival ---------------------------------------------------------------------------------

TEST(FireFsm, DrivesOntoThePatchThenStopsAndConfirmsArrivalOnce)
{
    Script s;
    s.run(5, switched());
    const auto on_patch = s.params().on_patch_ticks;
    ASSERT_GT(on_patch, 0u);
    // The first black reading, then on_patch_ticks - 1 more ticks of driving on.
    for (Tick k = 0; k < on_patch; ++k) {
        const auto out = s.step(switched(), k == 0 ? edge : black);
        EXPECT_EQ(out.actuation.behaviour, Behaviour::navigate_to_fire) << k;
        EXPECT_GT(std::abs(out.actuation.left_speed) + std::abs(out.actuation.right_speed), 0.0) << k;
        EXPECT_TRUE(out.requests.empty());
    }
    const auto out = s.step(switched(), black);
    EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0], (ChainRequest{Kind::confirm_arrival, Vec2{0.0, 0.0}, fire_id}));
    // Waits, without asking again while the arrival waits in its pool.
    for (int k = 0; k < 200; ++k)
        EXPECT_EQ(s.step(pending(switched()), black).actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
    EXPECT_EQ(s.count(Kind::confirm_arrival), 1u);
}

TEST(FireFsm, DrivingOntoThePatchTurnsTowardsTheBlackSide)
{
    // Met at a slant, the rim is under one sensor only: it curves into the patch.
    for (const auto& [ground, left_turn] : {std::pair{left_edge, true}, std::pair{right_edge, false}}) {
        Script s;
        const auto out = s.step(switched(), ground);
        EXPECT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
        EXPECT_GT(out.actuation.left_speed, 0.0);
        EXPECT_GT(out.actuation.right_speed, 0.0);
        if (left_turn)
            EXPECT_GT(out.actuation.right_speed, out.actuation.left_speed);
        else
            EXPECT_GT(out.actuation.left_speed, out.actuation.right_speed);
    }
}

TEST(FireFsm, OnThePatchTurnsAwayFromARobotInTheWayThenDrivesOn)
{
    // Members stopping where they meet one another would wall the rim off; turning in place keeps
    // the body where it is, at the patch.
    Proximity robot_ahead{};
    robot_ahead[0] = 0.6; // 17°: front left
    Script s;
    s.step(switched(), edge);
    auto out = s.step(switched(), black, Pose{}, robot_ahead);
    EXPECT_EQ(out.actuation.behaviour, Behaviour::navigate_to_fire);
    EXPECT_GT(out.actuation.left_speed, 0.0); // away from it, to the right, in place
    EXPECT_DOUBLE_EQ(out.actuation.left_speed, -out.actuation.right_speed);
    // The turn took the sensors off the patch: it turns on, back to black, and drives in.
    out = s.step(switched(), white);
    EXPECT_DOUBLE_EQ(out.actuation.left_speed, -out.actuation.right_speed);
    EXPECT_GT(out.actuation.left_speed, 0.0);
    out = s.step(switched(), black);
    EXPECT_GT(out.actuation.left_speed, 0.0);
    EXPECT_GT(out.actuation.right_speed, 0.0);
    EXPECT_EQ(s.count(Kind::confirm_arrival), 0u);
}

TEST(FireFsm, StopsEarlyOnThePatchWhenBlockedForAFullTurnOrWhereTheBlackEnds)
{
    Proximity robot_ahead{};
    robot_ahead[7] = 0.6; // 343°: front right
    Script blocked;
    blocked.step(switched(), edge);
    const auto full_turn = blocked.params().full_turn_ticks;
    for (Tick k = 0; k < full_turn; ++k)
        ASSERT_EQ(blocked.step(switched(), black, Pose{}, robot_ahead).actuation.behaviour, Behaviour::navigate_to_fire)
            << k;
    const auto out = blocked.step(switched(), black, Pose{}, robot_ahead);
    EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
    EXPECT_EQ(blocked.count(Kind::confirm_arrival), 1u);

    // Met at a slant: it is about to leave the patch on a short chord.
    Script chord;
    chord.step(switched(), right_edge);
    EXPECT_EQ(chord.step(switched(), white).actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
}

TEST(FireFsm, KeepsNavigatingOverWhiteGround)
{
    Script s;
    s.run(300, switched());
    EXPECT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
    EXPECT_TRUE(s.requests().empty());
}

// --- the S-GLBS trigger ----------------------------------------------------------------------

TEST(FireFsm, ShootsFromTheTickTheTriggerIsReachedForShootTicks)
{
    Script s;
    s.arrive();
    const Tick trigger = 300; // the trigger is reached at this tick
    while (s.tick() < trigger) {
        const auto out = s.step(ready(false), black);
        ASSERT_FALSE(out.actuation.water) << s.tick();
        ASSERT_EQ(out.actuation.behaviour, Behaviour::at_fire);
    }
    const auto shoot = s.params().shoot_ticks;
    ASSERT_GT(shoot, 1u);
    for (Tick k = 0; k < shoot; ++k) {
        const auto out = s.step(ready(), black);
        EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, true, Behaviour::extinguish})) << k;
    }
    for (int k = 0; k < 50; ++k)
        EXPECT_EQ(s.step(ready(), black).actuation, (Actuation{0.0, 0.0, false, Behaviour::done}));
    EXPECT_EQ(s.count(Kind::confirm_arrival), 1u);
}

TEST(FireFsm, LearningOfReadinessAfterTheTriggerShootsAtOnce)
{
    Script s;
    s.arrive();
    s.run(400, switched(), black);
    const auto out = s.step(ready(), black);
    EXPECT_TRUE(out.actuation.water);
    EXPECT_EQ(out.actuation.behaviour, Behaviour::extinguish);
}

TEST(FireFsm, AMemberOfRSyncThatIsNotAnExtinguisherNeverShoots)
{
    Script s;
    s.arrive();
    for (int k = 0; k < 1000; ++k) {
        const auto out = s.step(ready(true, false), black);
        ASSERT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire})) << k;
    }
}

TEST(FireFsm, ReadinessBeforeTheTriggerDoesNotShoot)
{
    Script s;
    s.arrive();
    s.run(100, ready(false), black);
    EXPECT_EQ(s.behaviour(), Behaviour::at_fire);
}

TEST(FireFsm, StopsShootingWhenThePatchTurnsWhite)
{
    Script s;
    s.arrive();
    s.skip_to(100);
    EXPECT_TRUE(s.step(ready(), black).actuation.water);
    EXPECT_TRUE(s.step(ready(), black).actuation.water);
    ASSERT_LT(2u, s.params().shoot_ticks);
    const auto out = s.step(ready(), white); // the world put the fire out
    EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::done}));
    EXPECT_EQ(s.behaviour(), Behaviour::done);
}

TEST(FireFsm, TheFirstShootingTickShootsEvenOverWhiteGround)
{
    // The world judges the S-GLBS by who starts shooting in the same tick: a robot whose sensors
    // have slid off the patch's edge still takes part.
    Script s;
    s.arrive();
    s.skip_to(100);
    EXPECT_TRUE(s.step(ready(), white).actuation.water);
    EXPECT_EQ(s.step(ready(), white).actuation.behaviour, Behaviour::done);
}

// --- determinism -----------------------------------------------------------------------------

TEST(FireFsm, SameSeedAndInputsGiveTheSameOutputs)
{
    auto run = [](std::uint64_t seed) {
        ScenarioConfig config;
        config.seed = seed;
        Controller c(config, 2);
        std::vector<Actuation> actuations;
        std::vector<ChainRequest> requests;
        for (Tick k = 0; k < 1500; ++k) {
            SensorReadings s;
            s.tick = k;
            s.pose = Pose{0.001 * static_cast<double>(k), -0.3, 0.01 * static_cast<double>(k)};
            s.ground = (k % 97 == 0 || k > 1000) ? black : white;
            s.proximity[k % proximity_sensor_count] = (k % 13 == 0) ? 0.6 : 0.0;
            GlbsView v = k < 300 ? GlbsView{} : k < 600 ? fire_known(false) : k < 1000 ? switched() : ready(k >= 1200);
            // A pool that keeps everything the robot sent.
            v.report_pending = count(requests, Kind::report_fire) > 0;
            v.confirm_pending = count(requests, Kind::confirm_fire) > 0;
            v.arrival_pending = count(requests, Kind::confirm_arrival) > 0;
            auto out = c.step(s, v);
            actuations.push_back(out.actuation);
            requests.insert(requests.end(), out.requests.begin(), out.requests.end());
        }
        return std::pair{actuations, requests};
    };
    const auto a = run(4);
    EXPECT_EQ(a, run(4));
    EXPECT_NE(a.first, run(5).first);
    // The script took it all the way: report, switch, arrival, shooting, done.
    EXPECT_EQ(a.first.back().behaviour, Behaviour::done);
    EXPECT_EQ(count(a.second, Kind::report_fire), 1u);
    EXPECT_EQ(count(a.second, Kind::confirm_arrival), 1u);
}

} // namespace
} // namespace swarm::controller
