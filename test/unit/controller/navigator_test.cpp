#include "node/controller/navigator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::controller {
namespace {

using Proximity = std::array<double, proximity_sensor_count>;

Navigator make_navigator() { return Navigator(Navigator::params_from(ScenarioConfig{})); }

Proximity only(std::size_t sensor, double value)
{
    Proximity p{};
    p[sensor] = value;
    return p;
}

/// Differential-drive kinematics over one tick, as the world integrates them.
Pose drive(const Pose& p, const WheelSpeeds& w, double dt = 0.1, double wheel_base = 0.053)
{
    const double v = (w.left + w.right) / 2.0;
    const double omega = (w.right - w.left) / wheel_base;
    const double theta = p.theta + omega * dt;
    return {p.x + v * std::cos(theta) * dt, p.y + v * std::sin(theta) * dt, wrap_angle(theta)};
}

TEST(Navigator, CurvesTowardsATargetSlightlyToTheLeftOrRight)
{
    auto nav = make_navigator();
    const auto left = nav.step(Pose{}, Vec2{1.0, 0.3}, Proximity{});
    EXPECT_GT(left.right, left.left);
    EXPECT_GT(left.left, 0.0); // still driving forward
    const auto right = nav.step(Pose{}, Vec2{1.0, -0.3}, Proximity{});
    EXPECT_GT(right.left, right.right);
    EXPECT_GT(right.right, 0.0);
}

TEST(Navigator, DrivesStraightAtCruiseSpeedWhenHeadingAtTheTarget)
{
    auto nav = make_navigator();
    const auto w = nav.step(Pose{0.0, 0.0, std::numbers::pi / 2}, Vec2{0.0, 2.0}, Proximity{});
    EXPECT_DOUBLE_EQ(w.left, ScenarioConfig{}.robot.cruise_speed);
    EXPECT_DOUBLE_EQ(w.right, ScenarioConfig{}.robot.cruise_speed);
}

TEST(Navigator, SlowsDownWhileItsHeadingIsOff)
{
    // So that it curves onto the line to the target instead of overshooting around it.
    auto nav = make_navigator();
    const auto w = nav.step(Pose{}, Vec2{1.0, 0.5}, Proximity{});
    EXPECT_LT((w.left + w.right) / 2.0, 0.95 * ScenarioConfig{}.robot.cruise_speed);
}

TEST(Navigator, TurnsInPlaceWhenTheTargetIsFarOffTheHeading)
{
    auto nav = make_navigator();
    const auto behind_left = nav.step(Pose{}, Vec2{-1.0, 0.2}, Proximity{});
    EXPECT_DOUBLE_EQ(behind_left.left, -behind_left.right);
    EXPECT_GT(behind_left.right, 0.0);
    const auto right = nav.step(Pose{}, Vec2{0.0, -1.0}, Proximity{});
    EXPECT_DOUBLE_EQ(right.left, -right.right);
    EXPECT_GT(right.left, 0.0);
}

TEST(Navigator, NeverCommandsMoreThanTheMotorLimit)
{
    auto nav = make_navigator();
    const double limit = ScenarioConfig{}.robot.max_wheel_speed;
    for (double angle = -3.1; angle < 3.1; angle += 0.05) {
        const auto w = nav.step(Pose{}, Vec2{std::cos(angle), std::sin(angle)}, Proximity{});
        EXPECT_LE(std::abs(w.left), limit + 1e-12) << angle;
        EXPECT_LE(std::abs(w.right), limit + 1e-12) << angle;
    }
}

TEST(Navigator, ReachesTheTargetFromAnyStartInAnEmptyScene)
{
    const Vec2 target{0.8, 0.5};
    const auto params = Navigator::params_from(ScenarioConfig{});
    for (const Pose start : {Pose{-1.0, -1.0, 2.0}, Pose{1.2, 1.2, 0.0}, Pose{0.8, -0.7, -1.5}, Pose{-0.3, 0.5, 0.0}}) {
        auto nav = make_navigator();
        Pose p = start;
        int k = 0;
        for (; k < 600 && !nav.searching(); ++k)
            p = drive(p, nav.step(p, target, Proximity{}));
        EXPECT_TRUE(nav.searching()) << start.x << "," << start.y;
        EXPECT_LE((p.position() - target).norm(), params.search_start + 0.01) << start.x << "," << start.y;
    }
}

TEST(Navigator, SearchesAlongAnOutwardSpiralAroundTheTargetAndStartsAgain)
{
    // The target is where the reporter stood, on the patch's rim: the patch may lie on any side.
    const Vec2 target{0.8, 0.5};
    const auto params = Navigator::params_from(ScenarioConfig{});
    auto nav = make_navigator();
    Pose p{0.0, 0.0, 0.0};
    while (!nav.searching())
        p = drive(p, nav.step(p, target, Proximity{}));
    double farthest = 0.0;
    double unwrapped = 0.0;
    auto bearing = [&] { return std::atan2(p.y - target.y(), p.x - target.x()); };
    double previous = bearing();
    bool back_near = false;
    for (int k = 0; k < 3000; ++k) {
        p = drive(p, nav.step(p, target, Proximity{}));
        const double distance = (p.position() - target).norm();
        unwrapped += wrap_angle(bearing() - previous);
        previous = bearing();
        farthest = std::max(farthest, distance);
        // Never far from the target: the search is local.
        ASSERT_LT(distance, params.search_radius + 0.1) << k;
        if (farthest > params.search_radius - 0.05 && distance < 0.2)
            back_near = true;
    }
    EXPECT_GT(farthest, params.search_radius - 0.05);
    EXPECT_GT(unwrapped, 4.0 * std::numbers::pi); // around it, counter-clockwise, more than once
    EXPECT_TRUE(back_near);                       // and it started again from the target
    nav.reset();
    EXPECT_FALSE(nav.searching());
    EXPECT_EQ(nav.state(), Navigator::State::steer);
}

TEST(Navigator, SearchesFromWhereItIsWhenSomethingBlocksTheWayNearTheTarget)
{
    const Vec2 target{1.0, 0.0};
    const auto params = Navigator::params_from(ScenarioConfig{});
    // Far away, an obstacle is only avoided.
    auto far = make_navigator();
    far.step(Pose{}, target, only(0, 0.5));
    EXPECT_FALSE(far.searching());
    EXPECT_EQ(far.state(), Navigator::State::avoid);
    // Within search_when_blocked of the target, it is most likely a robot already at the fire.
    auto near = make_navigator();
    const double distance = 0.2; // m: short of the target, beyond search_start
    ASSERT_GT(distance, params.search_start);
    near.step(Pose{target.x() - distance, 0.0, 0.0}, target, only(0, 0.5));
    EXPECT_TRUE(near.searching());
    EXPECT_EQ(near.state(), Navigator::State::avoid);
}

TEST(Navigator, TheSearchTurnsBackAtTheWalls)
{
    // The target 13 cm from a wall: the search sweeps the open side and never steers at a point
    // the robot cannot reach.
    ScenarioConfig config;
    config.arena.area = 4.0; // walls at ±1 m
    const auto params = Navigator::params_from(config);
    ASSERT_NEAR(params.reachable_half_side, 1.0 - config.robot.body_radius - config.robot.proximity_range, 1e-12);
    Navigator nav(params);
    const Vec2 target{0.87, 0.0};
    Pose p{0.5, -0.5, 0.0};
    while (!nav.searching())
        p = drive(p, nav.step(p, target, Proximity{}));
    double west = 0.0, north = -1.0, south = 1.0;
    for (int k = 0; k < 3000; ++k) {
        p = drive(p, nav.step(p, target, Proximity{}));
        ASSERT_LT(p.x, params.reachable_half_side + 0.05) << k;
        west = std::min(west, p.x - target.x());
        north = std::max(north, p.y);
        south = std::min(south, p.y);
    }
    EXPECT_LT(west, -0.4);
    EXPECT_GT(north, 0.3);
    EXPECT_LT(south, -0.3);
}

TEST(Navigator, TurnsAwayFromAnObstacleThenGetsPastItBeforeSteeringAgain)
{
    auto nav = make_navigator();
    const Vec2 target{1.0, 0.0};                               // dead ahead, behind the obstacle
    const auto avoid = nav.step(Pose{}, target, only(0, 0.5)); // 17°: front left
    EXPECT_EQ(nav.state(), Navigator::State::avoid);
    EXPECT_GT(avoid.left, 0.0);
    EXPECT_LT(avoid.right, 0.0);
    // Clear now, but facing away from the target: drive straight on first.
    const Pose turned{0.0, 0.0, -1.2};
    const double v = ScenarioConfig{}.robot.cruise_speed;
    const auto escape_ticks = Navigator::params_from(ScenarioConfig{}).escape_ticks;
    ASSERT_GT(escape_ticks, 0u);
    for (Tick k = 0; k < escape_ticks; ++k) {
        EXPECT_EQ(nav.step(turned, target, Proximity{}), (WheelSpeeds{v, v})) << k;
        EXPECT_EQ(nav.state(), Navigator::State::escape);
    }
    const auto steer = nav.step(turned, target, Proximity{});
    EXPECT_EQ(nav.state(), Navigator::State::steer);
    EXPECT_GT(steer.right, steer.left); // back towards the target, on its left
}

TEST(Navigator, KeepsItsAvoidanceDirectionUntilClear)
{
    auto nav = make_navigator();
    const auto first = nav.step(Pose{}, Vec2{1.0, 0.0}, only(7, 0.5)); // front right: turn left
    const auto second = nav.step(Pose{}, Vec2{1.0, 0.0}, only(0, 0.5));
    EXPECT_EQ(first, second);
    EXPECT_GT(first.right, 0.0);
}

TEST(Navigator, IgnoresObstaclesBesideAndBehind)
{
    auto nav = make_navigator();
    for (std::size_t s : {2u, 3u, 4u, 5u}) {
        nav.step(Pose{}, Vec2{1.0, 0.0}, only(s, 0.9));
        EXPECT_EQ(nav.state(), Navigator::State::steer) << "sensor " << s;
    }
}

} // namespace
} // namespace swarm::controller
