#include "node/controller/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::controller {
namespace {

using Kind = ChainRequest::Kind;
using Ground = std::array<double, ground_sensor_count>;
using Proximity = std::array<double, proximity_sensor_count>;

constexpr Ground white{1.0, 1.0, 1.0};
constexpr Ground black{0.0, 0.0, 0.0};
constexpr Ground edge{1.0, 0.3, 1.0}; // only the middle sensor is over the patch
constexpr std::uint32_t fire_id = 3;

GlbsView fire_known(bool confirmed = true)
{
    GlbsView v;
    v.fire_known = true;
    v.fire = fire_id;
    v.fire_location = Vec2{0.8, 0.5};
    v.confirmed = confirmed;
    return v;
}

GlbsView switched(bool in_r_async = true)
{
    auto v = fire_known();
    v.async_switched = true;
    v.in_r_async = in_r_async;
    return v;
}

GlbsView ready(double trigger_time, bool extinguisher = true)
{
    auto v = switched();
    v.arrived = true;
    v.sync_ready = true;
    v.in_r_sync = true;
    v.extinguisher = extinguisher;
    v.trigger_time = trigger_time;
    return v;
}

std::size_t count(const std::vector<ChainRequest>& requests, Kind kind)
{
    return static_cast<std::size_t>(
        std::ranges::count_if(requests, [&](const ChainRequest& r) { return r.kind == kind; }));
}

/// Drives one controller tick by tick, collecting every request it makes.
class Script {
public:
    explicit Script(RobotId id = 0, ScenarioConfig config = {}) : m_controller(config, id) {}

    ControllerOutput step(const GlbsView& view, const Ground& ground = white, const Pose& pose = {})
    {
        SensorReadings s;
        s.tick = m_tick++;
        s.pose = pose;
        s.ground = ground;
        auto out = m_controller.step(s, view);
        m_requests.insert(m_requests.end(), out.requests.begin(), out.requests.end());
        return out;
    }
    void run(int ticks, const GlbsView& view, const Ground& ground = white)
    {
        for (int k = 0; k < ticks; ++k)
            step(view, ground);
    }
    /// From exploring to at_fire: the switch, black ground, then on_patch_ticks of driving on.
    void arrive()
    {
        step(switched(), black);
        run(static_cast<int>(params().on_patch_ticks), switched(), black);
        ASSERT_EQ(behaviour(), Behaviour::at_fire);
    }

    Tick tick() const { return m_tick; }
    void skip_to(Tick t) { m_tick = t; }
    Behaviour behaviour() const { return m_controller.behaviour(); }
    const Controller::Params& params() const { return m_controller.params(); }
    const std::vector<ChainRequest>& requests() const { return m_requests; }
    std::size_t count(Kind kind) const { return controller::count(m_requests, kind); }

private:
    Controller m_controller;
    Tick m_tick = 0;
    std::vector<ChainRequest> m_requests;
};

// --- reporting -------------------------------------------------------------------------------

TEST(FireFsm, ReportsAFireOnceAtItsOwnPosition)
{
    Script s;
    const Pose pose{1.2, -0.5, 0.3};
    const auto out = s.step(GlbsView{}, edge, pose);
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0].kind, Kind::report_fire);
    EXPECT_EQ(out.requests[0].location, pose.position());
    // Its report is not on its chain yet, and it keeps seeing the fire: no second report.
    s.run(100, GlbsView{}, black);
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
    t.run(50, fire_known(false), black);
    EXPECT_EQ(t.count(Kind::report_fire), 0u);
    EXPECT_EQ(t.count(Kind::confirm_fire), 1u);
}

// --- confirming ------------------------------------------------------------------------------

TEST(FireFsm, ConfirmsAFireItsChainKnowsExactlyOnce)
{
    Script s;
    s.run(10, GlbsView{});
    const auto out = s.step(fire_known(false));
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0], (ChainRequest{Kind::confirm_fire, Vec2{0.0, 0.0}, fire_id}));
    // The confirmation is not on its chain yet: it must not send it again.
    s.run(200, fire_known(false));
    EXPECT_EQ(s.requests().size(), 1u);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
}

TEST(FireFsm, AReporterNeverConfirms)
{
    Script s;
    s.step(GlbsView{}, black);
    s.run(100, fire_known(true), black);
    EXPECT_EQ(s.count(Kind::confirm_fire), 0u);
    // Another robot's report reached its chain first: its own report, once mined, confirms that
    // fire (the contract joins reports of the same fire), so no separate confirmation.
    Script t;
    t.step(GlbsView{}, black);
    t.run(100, fire_known(false));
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

TEST(FireFsm, OutsideRAsyncKeepsExploringAndConfirmsOnce)
{
    Script s;
    auto view = switched(false);
    view.confirmed = false; // it learns of the fire only after the switch
    s.run(500, view);
    EXPECT_EQ(s.behaviour(), Behaviour::detect_fire);
    EXPECT_EQ(s.count(Kind::confirm_fire), 1u);
    EXPECT_EQ(s.requests().size(), 1u);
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

TEST(FireFsm, NavigationGetsWithinTenCentimetresOfTheFire)
{
    const ScenarioConfig config;
    Controller c(config, 0);
    const auto view = switched();
    Pose p{-1.0, -1.0, 2.5};
    for (Tick k = 0; k < 600; ++k) {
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
    }
    EXPECT_LT((p.position() - view.fire_location).norm(), 0.1);
}

// --- arrival ---------------------------------------------------------------------------------

TEST(FireFsm, DrivesOntoThePatchThenStopsAndConfirmsArrivalOnce)
{
    Script s;
    s.run(5, switched());
    const auto on_patch = s.params().on_patch_ticks;
    ASSERT_GT(on_patch, 0u);
    // The first black reading, then on_patch_ticks - 1 more ticks of driving on (the ground
    // under the sensors no longer matters).
    for (Tick k = 0; k < on_patch; ++k) {
        const auto out = s.step(switched(), k == 0 ? edge : white);
        EXPECT_EQ(out.actuation.behaviour, Behaviour::navigate_to_fire) << k;
        EXPECT_GT(std::abs(out.actuation.left_speed) + std::abs(out.actuation.right_speed), 0.0) << k;
        EXPECT_TRUE(out.requests.empty());
    }
    const auto out = s.step(switched(), black);
    EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
    ASSERT_EQ(out.requests.size(), 1u);
    EXPECT_EQ(out.requests[0], (ChainRequest{Kind::confirm_arrival, Vec2{0.0, 0.0}, fire_id}));
    // Waits, without asking again while the arrival is not yet on its chain.
    for (int k = 0; k < 200; ++k)
        EXPECT_EQ(s.step(switched(), black).actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire}));
    EXPECT_EQ(s.count(Kind::confirm_arrival), 1u);
}

TEST(FireFsm, KeepsNavigatingOverWhiteGround)
{
    Script s;
    s.run(300, switched());
    EXPECT_EQ(s.behaviour(), Behaviour::navigate_to_fire);
    EXPECT_TRUE(s.requests().empty());
}

// --- the S-GLBS trigger ----------------------------------------------------------------------

TEST(FireFsm, ShootsFromTheFirstTickAtOrAfterTheTriggerForShootTicks)
{
    Script s;
    s.arrive();
    const double trigger = 30.0; // tick 300
    while (s.tick() < 300) {
        const auto out = s.step(ready(trigger), black);
        ASSERT_FALSE(out.actuation.water) << s.tick();
        ASSERT_EQ(out.actuation.behaviour, Behaviour::at_fire);
    }
    const auto shoot = s.params().shoot_ticks;
    ASSERT_GT(shoot, 1u);
    for (Tick k = 0; k < shoot; ++k) {
        const auto out = s.step(ready(trigger), black);
        EXPECT_EQ(out.actuation, (Actuation{0.0, 0.0, true, Behaviour::extinguish})) << k;
    }
    for (int k = 0; k < 50; ++k)
        EXPECT_EQ(s.step(ready(trigger), black).actuation, (Actuation{0.0, 0.0, false, Behaviour::done}));
    EXPECT_EQ(s.count(Kind::confirm_arrival), 1u);
}

TEST(FireFsm, ATriggerARoundingErrorPastATicksTimeFiresAtThatTick)
{
    Script s;
    s.arrive();
    const double trigger = std::nextafter(2.2, 3.0); // e.g. a timestamp in ms turned into s
    while (s.tick() < 22)
        ASSERT_FALSE(s.step(ready(trigger), black).actuation.water);
    EXPECT_TRUE(s.step(ready(trigger), black).actuation.water);
}

TEST(FireFsm, LearningOfReadinessAfterTheTriggerShootsAtOnce)
{
    Script s;
    s.arrive();
    s.run(400, switched(), black);
    ASSERT_GT(static_cast<double>(s.tick()) * 0.1, 30.0);
    const auto out = s.step(ready(30.0), black);
    EXPECT_TRUE(out.actuation.water);
    EXPECT_EQ(out.actuation.behaviour, Behaviour::extinguish);
}

TEST(FireFsm, AMemberOfRSyncThatIsNotAnExtinguisherNeverShoots)
{
    Script s;
    s.arrive();
    for (int k = 0; k < 1000; ++k) {
        const auto out = s.step(ready(10.0, false), black);
        ASSERT_EQ(out.actuation, (Actuation{0.0, 0.0, false, Behaviour::at_fire})) << k;
    }
}

TEST(FireFsm, ReadinessWithoutATriggerTimeDoesNotShoot)
{
    Script s;
    s.arrive();
    auto view = ready(0.0);
    view.trigger_time.reset();
    s.run(100, view, black);
    EXPECT_EQ(s.behaviour(), Behaviour::at_fire);
}

TEST(FireFsm, StopsShootingWhenThePatchTurnsWhite)
{
    Script s;
    s.arrive();
    s.skip_to(100);
    EXPECT_TRUE(s.step(ready(10.0), black).actuation.water);
    EXPECT_TRUE(s.step(ready(10.0), black).actuation.water);
    ASSERT_LT(2u, s.params().shoot_ticks);
    const auto out = s.step(ready(10.0), white); // the world put the fire out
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
    EXPECT_TRUE(s.step(ready(10.0), white).actuation.water);
    EXPECT_EQ(s.step(ready(10.0), white).actuation.behaviour, Behaviour::done);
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
            GlbsView v = k < 300 ? GlbsView{} : k < 600 ? fire_known(false) : k < 1000 ? switched() : ready(120.0);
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
