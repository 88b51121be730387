#include "world/core/kinematics.hpp"

#include "world/core/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace swarm::world {
namespace {

constexpr double wheel_base = 0.053; // ARGoS e-puck model
constexpr double dt = 0.1;

TEST(Kinematics, EqualWheelsDriveStraightAlongTheHeading)
{
    const Pose start{1.0, 2.0, 0.3};
    const Pose end = integrate(start, 0.1, 0.1, wheel_base, dt);
    EXPECT_NEAR(end.x, 1.0 + 0.01 * std::cos(0.3), 1e-15);
    EXPECT_NEAR(end.y, 2.0 + 0.01 * std::sin(0.3), 1e-15);
    EXPECT_DOUBLE_EQ(end.theta, 0.3);
}

TEST(Kinematics, OppositeWheelsSpinInPlace)
{
    const Pose start{0.4, -0.2, 1.0};
    const Pose end = integrate(start, -0.05, 0.05, wheel_base, dt);
    EXPECT_EQ(end.x, start.x);
    EXPECT_EQ(end.y, start.y);
    const double omega = 0.1 / wheel_base;
    EXPECT_NEAR(end.theta, wrap_angle(1.0 + omega * dt), 1e-12);
}

TEST(Kinematics, DrivingStraightKeepsTheHeadingExactly)
{
    EXPECT_EQ(integrate(Pose{0, 0, 0.3}, 0.0, 0.0, wheel_base, dt).theta, 0.3);
    EXPECT_EQ(integrate(Pose{0, 0, -3.0}, 0.1, 0.1, wheel_base, dt).theta, -3.0);
}

TEST(Kinematics, ThetaIsWrapped)
{
    const Pose end = integrate(Pose{0, 0, 3.1}, -0.1, 0.1, wheel_base, dt);
    EXPECT_GE(end.theta, -std::numbers::pi);
    EXPECT_LT(end.theta, std::numbers::pi);
    EXPECT_NEAR(end.theta, 3.1 + 0.2 / wheel_base * dt - 2 * std::numbers::pi, 1e-12);
}

void expect_on_arc(const Pose& start, double left, double right)
{
    const double v = 0.5 * (left + right);
    const double omega = (right - left) / wheel_base;
    const double radius = v / omega;
    // Instantaneous centre of curvature: radius to the left of the heading.
    const Vec2 icc{start.x - radius * std::sin(start.theta), start.y + radius * std::cos(start.theta)};
    const Pose end = integrate(start, left, right, wheel_base, dt);
    const double theta = start.theta + omega * dt;
    EXPECT_NEAR((end.position() - icc).norm(), std::abs(radius), 1e-12);
    EXPECT_NEAR(end.x, icc.x() + radius * std::sin(theta), 1e-12);
    EXPECT_NEAR(end.y, icc.y() - radius * std::cos(theta), 1e-12);
    EXPECT_NEAR(end.theta, wrap_angle(theta), 1e-12);
}

TEST(Kinematics, UnequalWheelsFollowTheArcAroundTheIcc)
{
    expect_on_arc(Pose{0.1, 0.2, 0.5}, 0.05, 0.1);    // left turn
    expect_on_arc(Pose{-0.3, 0.0, -2.0}, 0.12, 0.02); // right turn
    expect_on_arc(Pose{0.0, 0.0, 0.0}, -0.1, -0.04);  // reversing
}

TEST(Kinematics, OneTickEqualsManySmallOnes)
{
    // Exact integration: splitting the tick must not change the result.
    const Pose start{0.0, 0.0, 0.7};
    Pose stepped = start;
    for (int i = 0; i < 1000; ++i)
        stepped = integrate(stepped, 0.03, 0.11, wheel_base, dt / 1000);
    const Pose once = integrate(start, 0.03, 0.11, wheel_base, dt);
    EXPECT_NEAR(stepped.x, once.x, 1e-12);
    EXPECT_NEAR(stepped.y, once.y, 1e-12);
    EXPECT_NEAR(stepped.theta, once.theta, 1e-12);
}

TEST(Kinematics, NearlyEqualWheelsStayNumericallyStable)
{
    const Pose end = integrate(Pose{0, 0, 0}, 0.1, 0.1 + 1e-13, wheel_base, dt);
    EXPECT_NEAR(end.x, 0.5 * (0.2 + 1e-13) * dt, 1e-17);
    // y = chord·sin(ωdt/2) ≈ v·dt·ωdt/2: the tiny left turn is kept, not rounded away.
    const double omega = ((0.1 + 1e-13) - 0.1) / wheel_base; // as rounded in the world
    EXPECT_NEAR(end.y, 0.01 * omega * dt / 2, 1e-6 * 0.01 * omega * dt / 2);
}

TEST(Kinematics, WheelSpeedIsClampedToTheMotorLimit)
{
    EXPECT_DOUBLE_EQ(clamp_wheel_speed(0.5, 0.129), 0.129);
    EXPECT_DOUBLE_EQ(clamp_wheel_speed(-0.5, 0.129), -0.129);
    EXPECT_DOUBLE_EQ(clamp_wheel_speed(0.05, 0.129), 0.05);
    EXPECT_DOUBLE_EQ(clamp_wheel_speed(std::numeric_limits<double>::quiet_NaN(), 0.129), 0.0);
    EXPECT_DOUBLE_EQ(clamp_wheel_speed(std::numeric_limits<double>::infinity(), 0.129), 0.0);
}

TEST(Kinematics, WorldClampsCommandedWheelSpeeds)
{
    ScenarioConfig config;
    config.swarm.robots = 1;
    World world(config);
    world.place(0, Pose{0.0, 0.0, 0.0});
    const std::vector<Actuation> fast{Actuation{10.0, 10.0}};
    world.step(fast);
    EXPECT_NEAR(world.pose(0).x, config.robot.max_wheel_speed * config.clock.tick, 1e-15);
    EXPECT_NEAR(world.pose(0).y, 0.0, 1e-15);
}

} // namespace
} // namespace swarm::world
