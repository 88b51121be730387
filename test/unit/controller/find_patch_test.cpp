// Closed loop: the controller drives a unicycle over a synthetic floor, from the chain's reported
// fire point (where the reporter stood, on the patch's rim) onto the patch itself.
#include "node/controller/controller.hpp"
#include "test/unit/controller/script.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::controller {
namespace {

using namespace test;

constexpr double patch_radius = 0.3; // m (paper, Table 1: 60 cm diameter)

struct Floor {
    Vec2 centre;
    bool black_at(const Vec2& p) const { return (p - centre).norm() < patch_radius; }
};

GlbsView member_of_r_async(const Vec2& reported)
{
    GlbsView v;
    v.fire_known = true;
    v.fire_location = reported;
    v.confirmed = true;
    v.async_switched = true;
    v.in_r_async = true;
    v.confirm_pending = false;
    return v;
}

SensorReadings sense(const ScenarioConfig& config, const Pose& p, const Floor& floor, Tick tick)
{
    SensorReadings s;
    s.tick = tick;
    s.pose = p;
    const double c = std::cos(p.theta), sn = std::sin(p.theta);
    for (std::size_t i = 0; i < ground_sensor_count; ++i) {
        const Vec2& q = config.robot.ground_sensors[i];
        const Vec2 at = p.position() + Vec2{c * q.x() - sn * q.y(), sn * q.x() + c * q.y()};
        s.ground[i] = floor.black_at(at) ? 0.0 : 1.0;
    }
    return s;
}

/// Differential drive over one tick, as the world integrates it (motor limit included).
Pose drive(const ScenarioConfig& config, const Pose& p, const Actuation& a)
{
    const double limit = config.robot.max_wheel_speed;
    const double l = std::clamp(a.left_speed, -limit, limit), r = std::clamp(a.right_speed, -limit, limit);
    const double v = (l + r) / 2.0;
    const double omega = (r - l) / config.robot.wheel_base;
    const double theta = wrap_angle(p.theta + omega * config.clock.tick);
    return {p.x + v * std::cos(theta) * config.clock.tick, p.y + v * std::sin(theta) * config.clock.tick, theta};
}

/// Where an explorer goes: its centre's path, from `start`, with its chain in `view`.
std::vector<Vec2> explore(const GlbsView& view, const Floor& floor, Pose start, Tick ticks, std::uint64_t seed = 1)
{
    ScenarioConfig config;
    config.seed = seed;
    Controller c(config, 4);
    Pose p = start;
    std::vector<Vec2> path;
    for (Tick k = 0; k < ticks; ++k) {
        const auto a = c.step(sense(config, p, floor, k), view).actuation;
        EXPECT_EQ(a.behaviour, Behaviour::detect_fire);
        p = drive(config, p, a);
        path.push_back(p.position());
    }
    return path;
}

struct Outcome {
    Behaviour behaviour = Behaviour::navigate_to_fire;
    Tick ticks = 0;
    Vec2 position;
};

/// An arena big enough that its walls never matter here.
ScenarioConfig open_arena()
{
    ScenarioConfig config;
    config.arena.area = 28.0;
    return config;
}

Outcome run(const Vec2& reported, const Floor& floor, Pose start, Tick max_ticks)
{
    const ScenarioConfig config = open_arena();
    Controller c(config, 0);
    const auto view = member_of_r_async(reported);
    Pose p = start;
    for (Tick k = 0; k < max_ticks; ++k) {
        const auto a = c.step(sense(config, p, floor, k), view).actuation;
        if (a.behaviour == Behaviour::at_fire)
            return {a.behaviour, k, p.position()};
        p = drive(config, p, a);
    }
    return {c.behaviour(), max_ticks, p.position()};
}

TEST(FindPatch, FromTheReportersRimPointOntoThePatchFromEveryApproach)
{
    // The patch's centre 0.3 m from the reported point, in eight directions; the robot starts
    // 1.5 m from the point in eight directions, facing every way: 1.5 m at cruise speed is 15 s,
    // and the bound leaves a minute of search.
    const Vec2 reported{0.4, -0.2};
    constexpr Tick bound = 750;
    int cases = 0;
    for (int i = 0; i < 8; ++i) {
        const double patch_dir = i * std::numbers::pi / 4.0 + 0.1;
        const Floor floor{reported + patch_radius * Vec2{std::cos(patch_dir), std::sin(patch_dir)}};
        for (int j = 0; j < 8; ++j) {
            const double start_dir = j * std::numbers::pi / 4.0;
            const Pose start{reported.x() + 1.5 * std::cos(start_dir), reported.y() + 1.5 * std::sin(start_dir),
                             wrap_angle(0.7 * j + 0.3 * i)};
            // Starting on the patch's side would cross it on the way; what matters is the rest.
            if (floor.black_at(start.position()))
                continue;
            const auto outcome = run(reported, floor, start, bound);
            ++cases;
            EXPECT_EQ(outcome.behaviour, Behaviour::at_fire) << "patch " << i << " start " << j;
            // On the patch, not on its rim: it drove on, so later members find the rim free.
            EXPECT_LT((outcome.position - floor.centre).norm(), patch_radius - 0.03) << "patch " << i << " start " << j;
        }
    }
    EXPECT_EQ(cases, 64);
}

// --- later members, robots already at the fire, walls ------------------------------------------

/// Robots standing still (at the fire) and the arena's walls, seen by the proximity sensors as the
/// world computes them: a ray from the body's edge, reading 1 - distance / range.
struct Obstacles {
    std::vector<Vec2> robots;
    double half_side = 1e9; ///< m: walls at |x|, |y| = half_side

    double ray(const Vec2& origin, const Vec2& dir, double body_radius) const
    {
        double nearest = 1e9;
        for (int axis = 0; axis < 2; ++axis)
            if (dir[axis] != 0.0)
                nearest = std::min(nearest, ((dir[axis] > 0 ? half_side : -half_side) - origin[axis]) / dir[axis]);
        for (const auto& c : robots) {
            // Ray against a disc of body_radius around c.
            const Vec2 oc = origin - c;
            const double b = oc.dot(dir), q = oc.squaredNorm() - body_radius * body_radius;
            const double disc = b * b - q;
            if (disc >= 0.0 && -b - std::sqrt(disc) >= 0.0)
                nearest = std::min(nearest, -b - std::sqrt(disc));
        }
        return nearest;
    }
    bool collides(const Vec2& p, double body_radius) const
    {
        if (std::abs(p.x()) > half_side - body_radius || std::abs(p.y()) > half_side - body_radius)
            return true;
        return std::ranges::any_of(robots, [&](const Vec2& c) { return (p - c).norm() < 2.0 * body_radius; });
    }
};

Outcome run_among(const ScenarioConfig& config, const Vec2& reported, const Floor& floor, const Obstacles& scene,
                  Pose start, Tick max_ticks)
{
    Controller c(config, 0);
    const auto view = member_of_r_async(reported);
    Pose p = start;
    for (Tick k = 0; k < max_ticks; ++k) {
        auto s = sense(config, p, floor, k);
        for (std::size_t i = 0; i < proximity_sensor_count; ++i) {
            const double angle = p.theta + deg_to_rad(config.robot.proximity_angles_deg[i]);
            const Vec2 dir{std::cos(angle), std::sin(angle)};
            const double d = scene.ray(p.position() + config.robot.body_radius * dir, dir, config.robot.body_radius);
            s.proximity[i] =
                d <= config.robot.proximity_range ? std::clamp(1.0 - d / config.robot.proximity_range, 0.0, 1.0) : 0.0;
        }
        const auto a = c.step(s, view).actuation;
        if (a.behaviour == Behaviour::at_fire)
            return {a.behaviour, k, p.position()};
        // A move into a wall or a robot does not happen (the world would stop the body there).
        const Pose next = drive(config, p, a);
        p = scene.collides(next.position(), config.robot.body_radius) ? Pose{p.x, p.y, next.theta} : next;
    }
    return {c.behaviour(), max_ticks, p.position()};
}

TEST(FindPatch, ALaterMemberGetsPastTheRobotsAtTheReportedPointBesideAWall)
{
    // The reporter stood 13 cm from the east wall (its centre 3 cm outside the rim); the members
    // that arrived first stopped on the rim on both sides of the point, 8 cm apart (a body and
    // a centimetre). A later member still gets onto the patch within a minute: its search must
    // not follow points behind the wall (it would slide along the wall, away from the fire).
    ScenarioConfig config;
    config.arena.area = 4.0; // walls at ±1 m
    const Vec2 reported{0.87, 0.0};
    const double outwards = deg_to_rad(-43.0); // from the patch's centre to the point
    const Floor floor{reported - (patch_radius + 0.03) * Vec2{std::cos(outwards), std::sin(outwards)}};
    Obstacles scene;
    scene.half_side = 1.0;
    for (int k = -3; k <= 3; ++k) {
        const double a = outwards + k * 0.08 / (patch_radius - 0.03);
        scene.robots.push_back(floor.centre + (patch_radius - 0.03) * Vec2{std::cos(a), std::sin(a)});
    }
    for (const Pose start : {Pose{0.9, -0.9, 1.6}, Pose{0.5, -0.9, 0.8}, Pose{0.9, 0.5, -1.6}, Pose{0.2, -0.9, 0.2}}) {
        ASSERT_FALSE(scene.collides(start.position(), config.robot.body_radius));
        ASSERT_FALSE(floor.black_at(start.position()));
        const auto outcome = run_among(config, reported, floor, scene, start, 600);
        EXPECT_EQ(outcome.behaviour, Behaviour::at_fire) << start.x << "," << start.y;
        EXPECT_LT((outcome.position - floor.centre).norm(), patch_radius + config.robot.body_radius)
            << start.x << "," << start.y;
    }
}

// --- robots that are not members keep off the patch ---------------------------------------------

TEST(KeepOffPatch, AnExplorerTurnsAwayFromBlackWhenItsChainKnowsTheFire)
{
    for (const auto& view : {fire_known(true), fire_known(false), switched(false)}) {
        Script left;
        const auto away_right = left.step(view, left_edge).actuation;
        EXPECT_GT(away_right.left_speed, 0.0);
        EXPECT_LT(away_right.right_speed, 0.0);
        Script right;
        const auto away_left = right.step(view, right_edge).actuation;
        EXPECT_LT(away_left.left_speed, 0.0);
        EXPECT_GT(away_left.right_speed, 0.0);
        Script ahead;
        const auto in_place = ahead.step(view, edge).actuation;
        EXPECT_DOUBLE_EQ(in_place.left_speed, -in_place.right_speed);
        EXPECT_EQ(ahead.behaviour(), Behaviour::detect_fire);
    }
}

TEST(KeepOffPatch, AnExplorerHeadingForTheKnownPatchStaysOffItButDrivesOverAnUnknownOne)
{
    const Floor floor{Vec2{0.0, 0.0}};
    auto deepest = [&](const std::vector<Vec2>& path) {
        double d = -1.0;
        for (const auto& q : path)
            d = std::max(d, patch_radius - (q - floor.centre).norm());
        return d;
    };
    int onto_unknown = 0;
    for (int i = 0; i < 12; ++i) {
        // 0.2 m outside the rim, heading at the patch or across it.
        const double from = i * std::numbers::pi / 6.0;
        const Pose start{0.5 * std::cos(from), 0.5 * std::sin(from),
                         wrap_angle(from + std::numbers::pi + 0.05 * (i - 6))};
        const auto seed = static_cast<std::uint64_t>(i);
        // The sensors, 3 cm ahead, see the rim first: the centre stays outside the patch.
        EXPECT_LT(deepest(explore(fire_known(), floor, start, 100, seed)), 0.0) << i;
        // The same walk over a fire its chain does not know (a random turn may take it elsewhere).
        if (deepest(explore(GlbsView{}, floor, start, 100, seed)) > 0.05)
            ++onto_unknown;
    }
    EXPECT_GE(onto_unknown, 8);
}

TEST(KeepOffPatch, AnUnknownFireIsNoObstacle)
{
    // Exploring over an unknown patch is exactly the random walk: it reports, and drives on.
    ScenarioConfig config;
    config.seed = 9;
    Script s(5, config);
    RandomWalk walk(RandomWalk::params_from(config), Rng(config.seed, rng_stream::controller_base + 5));
    for (int k = 0; k < 100; ++k) {
        const auto out = s.step(k == 0 ? GlbsView{} : pending(GlbsView{}), k % 3 == 0 ? left_edge : black);
        const auto w = walk.step(Proximity{});
        EXPECT_EQ(out.actuation, (Actuation{w.left, w.right, false, Behaviour::detect_fire})) << k;
    }
    EXPECT_EQ(s.count(Kind::report_fire), 1u);
}

TEST(KeepOffPatch, ANonMemberOnThePatchDrivesOffIt)
{
    // It lost its membership while waiting there: black all round, so no turn frees the way.
    const Floor floor{Vec2{0.0, 0.0}};
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const auto path =
            explore(switched(false), floor, Pose{0.05, -0.02, 0.3 * static_cast<double>(seed)}, 600, seed);
        const auto off =
            std::ranges::find_if(path, [&](const Vec2& q) { return (q - floor.centre).norm() > patch_radius; });
        ASSERT_NE(off, path.end()) << seed;
        EXPECT_LT(off - path.begin(), 150) << seed; // 15 s: a full turn, then half a patch
        // And it keeps off it afterwards.
        for (auto q = off; q != path.end(); ++q)
            EXPECT_GT((*q - floor.centre).norm(), patch_radius - 0.01) << seed;
    }
}

} // namespace
} // namespace swarm::controller
