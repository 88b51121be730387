// The controller acts on the chain it holds now: requests that a reorg dropped or that reverted
// go out again, and a reorg that takes its membership of R_async away sends it back to exploring.
#include "node/controller/controller.hpp"
#include "test/unit/controller/script.hpp"

#include <gtest/gtest.h>

namespace swarm::controller {
namespace {

using namespace test;

GlbsView with_confirm_pending(GlbsView v)
{
    v.confirm_pending = true;
    return v;
}

GlbsView with_arrival_pending(GlbsView v)
{
    v.arrival_pending = true;
    return v;
}

// --- resending -------------------------------------------------------------------------------

TEST(Resend, TheBoundIsTwoBlockPeriods)
{
    ScenarioConfig config;
    config.chain.period = 3.0;
    EXPECT_EQ(Controller::params_from(config).resend_after, 60u);
    EXPECT_EQ(Controller::params_from(ScenarioConfig{}).resend_after, 40u);
}

TEST(Resend, AConfirmationThatRevertedGoesOutAgainAfterTheBound)
{
    Script s;
    const auto bound = s.params().resend_after;
    ASSERT_GT(bound, 10u);
    s.step(fire_known(false)); // tick 0: the first confirmation, at once
    ASSERT_EQ(s.count(Kind::confirm_fire), 1u);
    // It waits in the pool, then a block includes it and it reverts: neither on the head nor
    // pending. Not before the bound...
    s.run(5, with_confirm_pending(fire_known(false)));
    while (s.tick() < bound)
        s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
    // ... but at it.
    const auto out = s.step(fire_known(false));
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0], (ChainRequest{Kind::confirm_fire, Vec2{0.0, 0.0}, fire_id}));
    // And again one bound after that, while it is still needed.
    s.run(bound - 1, fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 2u);
    s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 3u);
}

TEST(Resend, NotWhileTheTransactionIsPending)
{
    Script s;
    const auto bound = s.params().resend_after;
    s.step(fire_known(false));
    s.run(3 * bound, with_confirm_pending(fire_known(false)));
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
    // The pool lost it long after the bound: at once.
    s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 2u);
}

TEST(Resend, AConfirmationAReorgDroppedGoesOutAgain)
{
    Script s;
    const auto bound = s.params().resend_after;
    s.step(fire_known(false));
    s.run(10, with_confirm_pending(fire_known(false)));
    s.run(20, fire_known(true)); // on the head
    // A reorg to a chain without it, and the pool did not take it back.
    while (s.tick() < bound)
        s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
    s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 2u);
    // Back on the head: needed no more.
    s.run(5 * bound, fire_known(true));
    EXPECT_EQ(s.count(Kind::confirm_fire), 2u);
}

TEST(Resend, AReportAReorgDroppedGoesOutAgainWithTheSameLocation)
{
    Script s;
    const auto bound = s.params().resend_after;
    const Pose seen{1.2, -0.5, 0.3};
    s.step(GlbsView{}, edge, seen);
    s.run(10, pending(GlbsView{}));
    s.run(20, fire_known(true));
    // The reorg took the fire away; the robot is elsewhere now, over white floor.
    while (s.tick() < bound)
        s.step(GlbsView{}, white, Pose{-2.0, 2.0, 0.0});
    EXPECT_EQ(s.count(Kind::report_fire), 1u);
    const auto out = s.step(GlbsView{}, white, Pose{-2.0, 2.0, 0.0});
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0].kind, Kind::report_fire);
    EXPECT_EQ(out.requests[0].location, seen.position());
}

TEST(Resend, AReportThatIsLostIsReplacedByAConfirmationOnceAnotherReportIsKnown)
{
    // Its report stands for its confirmation while it may still be mined; once it is neither on
    // the head nor pending, it confirms the fire the head knows.
    Script s;
    const auto bound = s.params().resend_after;
    s.step(GlbsView{}, black);
    auto waiting = fire_known(false);
    waiting.report_pending = true;
    s.run(3 * bound, waiting);
    EXPECT_EQ(s.count(Kind::confirm_fire), 0u);
    s.step(fire_known(false));
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
    EXPECT_EQ(s.count(Kind::report_fire), 1u);
}

TEST(Resend, NeverAConfirmationOnceTheSwitchIsOn)
{
    Script s;
    s.step(fire_known(false));
    auto after_switch = switched(false);
    after_switch.confirmed = false; // its confirmation reverted with switch_already_on
    s.run(20 * s.params().resend_after, after_switch);
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
}

TEST(Resend, AnArrivalThatRevertedGoesOutAgainAfterTheBound)
{
    Script s;
    const auto bound = s.params().resend_after;
    s.arrive();
    ASSERT_EQ(s.count(Kind::confirm_arrival), 1u);
    const Tick sent = s.tick() - 1;
    // It reverted (not_in_r_async on the chain that included it, which did not have the robot
    // in R_async yet).
    s.run(5, with_arrival_pending(switched()), black);
    while (s.tick() < sent + bound)
        s.step(switched(), black);
    EXPECT_EQ(s.count(Kind::confirm_arrival), 1u);
    s.step(switched(), black);
    EXPECT_EQ(s.count(Kind::confirm_arrival), 2u);
    // Not while pending, nor once it is on the head, nor once the S-GLBS is ready.
    s.run(3 * bound, with_arrival_pending(switched()), black);
    auto arrived = switched();
    arrived.arrived = true;
    s.run(3 * bound, arrived, black);
    auto ready_without_it = switched();
    ready_without_it.sync_ready = true;
    s.run(3 * bound, ready_without_it, black);
    EXPECT_EQ(s.count(Kind::confirm_arrival), 2u);
    EXPECT_EQ(s.behaviour(), Behaviour::at_fire);
}

// --- membership of R_async -------------------------------------------------------------------

TEST(Membership, LeavesNavigationWhenAReorgRemovesItAndGoesBackWhenItReturns)
{
    for (const auto& lost : {switched(false), fire_known(true)}) { // another R_async; no switch
        Script s;
        s.run(10, switched());
        ASSERT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
        auto out = s.step(lost);
        EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
        EXPECT_EQ(out.actuation.behaviour, Behaviour::detect_fire);
        s.run(50, lost);
        EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
        out = s.step(switched());
        EXPECT_EQ(out.actuation.behaviour, Behaviour::navigate_to_fire);
    }
}

TEST(Membership, LeavesTheFireWhenAReorgRemovesItAndAsksNothingMeanwhile)
{
    Script s;
    s.arrive();
    const auto requests = s.requests().size();
    const auto out = s.step(switched(false), black);
    EXPECT_EQ(out.actuation.behaviour, Behaviour::detect_fire);
    // A non-member on the patch drives off it (it does not wait there).
    EXPECT_GT(std::abs(out.actuation.left_speed) + std::abs(out.actuation.right_speed), 0.0);
    s.run(5 * s.params().resend_after, switched(false), black);
    EXPECT_EQ(s.requests().size(), requests);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
    // Member again: it drives onto the patch again, and arrives again.
    s.arrive();
    EXPECT_EQ(s.count(Kind::confirm_arrival), 2u);
}

TEST(Membership, ComesBackWithItsNavigationReset)
{
    // It had seen black and was driving onto the patch when it lost its membership. Member again,
    // far from the patch: it navigates from scratch, it does not stop where it is.
    Script s;
    s.step(switched(), black);
    s.step(switched(false), white);
    s.run(3 * s.params().on_patch_ticks, switched(), white);
    EXPECT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
    EXPECT_EQ(s.count(Kind::confirm_arrival), 0u);
}

TEST(Membership, AShootingRobotStaysShooting)
{
    Script s;
    s.arrive();
    s.skip_to(100);
    EXPECT_TRUE(s.step(ready(), black).actuation.water);
    EXPECT_EQ(s.step(switched(false), black).actuation, (Actuation{0.0, 0.0, true, Behaviour::extinguish}));
    s.run(100, GlbsView{}, black);
    EXPECT_EQ(s.behaviour(), Behaviour::done);
    EXPECT_TRUE(s.step(GlbsView{}, black).requests.empty());
}

} // namespace
} // namespace swarm::controller
