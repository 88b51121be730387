#include "world/core/world.hpp"

#include "world/core/collision.hpp"
#include "world/core/ground.hpp"
#include "world/core/kinematics.hpp"
#include "world/core/line_of_sight.hpp"
#include "world/core/placement.hpp"
#include "world/core/proximity.hpp"
#include "world/core/range_and_bearing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace swarm::world {

namespace {

// A body within this distance of a robot's centre can be hit by one of its proximity rays.
double proximity_reach(const RobotConfig& robot) { return 2.0 * robot.body_radius + robot.proximity_range; }

SpatialGrid make_grid(const ScenarioConfig& config, double half_side)
{
    // Cells about as large as the longest query (comm range), so a query touches 2×2 to 3×3 cells.
    return SpatialGrid(half_side, std::max(config.comm.range, proximity_reach(config.robot)));
}

// An impossible layout is a config the World cannot be built from: the constructor's contract.
template <class T> T placed_or_throw(Placed<T> placed)
{
    if (!placed)
        throw std::invalid_argument(placed.reason());
    return std::move(placed).value();
}

} // namespace

World::World(const ScenarioConfig& config) : m_config(config), m_arena{0.5 * config.arena.side()}
{
    Rng fire_rng(config.seed, rng_stream::fire);
    m_fire = placed_or_throw(place_fire(m_arena, config.fire.diameter, fire_rng));
    Rng placement_rng(config.seed, rng_stream::placement);
    m_poses =
        placed_or_throw(place_robots(config.swarm.robots, m_arena, config.robot.body_radius, m_fire, placement_rng));
    m_alive.assign(m_poses.size(), true);
    m_water.assign(m_poses.size(), false);
    m_grid = make_grid(config, m_arena.half_side);
    refresh_grid_and_links();
}

std::size_t World::robot_count() const { return m_poses.size(); }

Tick World::tick() const { return m_tick; }

double World::sim_time() const { return static_cast<double>(m_tick) * m_config.clock.tick; }

const Pose& World::pose(RobotId id) const { return m_poses.at(id); }

const FirePatch& World::fire() const { return m_fire; }

double World::arena_half_side() const { return m_arena.half_side; }

SensorReadings World::sense(RobotId id) const
{
    SensorReadings readings;
    readings.tick = m_tick;
    readings.pose = pose(id);
    std::vector<RobotId> nearby;
    m_grid.candidates(readings.pose.position(), proximity_reach(m_config.robot), nearby);
    readings.proximity = proximity_readings(id, m_poses, nearby, m_config.robot, m_arena);
    readings.ground = ground_readings(readings.pose, m_config.robot.ground_sensors, m_fire);
    readings.neighbours = rab_readings(id, m_poses, m_links);
    return readings;
}

const LinkMask& World::links() const { return m_links; }

void World::set_alive(RobotId id, bool alive)
{
    if (m_alive.at(id) == alive)
        return;
    m_alive[id] = alive;
    refresh_links();
}

bool World::alive(RobotId id) const { return m_alive.at(id); }

// Collision scheme (deterministic, no overlap ever): robots move one at a time in id order. Each
// computes its target pose by exact integration; if the target disc overlaps a wall or another
// body — at that body's current position, i.e. already moved if its id is lower — the robot
// keeps the largest free fraction of its translation found by bisection (collision.hpp) and
// still turns fully (a turn never changes the disc it occupies). Dead robots stay put but block.
// Unlike ARGoS's dynamics2d engine there is no pushing or sliding: a blocked e-puck stalls in
// contact, which is what its controller's obstacle avoidance is there for.
void World::step(std::span<const Actuation> actuation)
{
    const RobotConfig& robot = m_config.robot;
    const double dt = m_config.clock.tick;
    // No body moves farther than this in a tick (|chord| ≤ |v|·dt ≤ max wheel speed·dt), so bodies
    // filed in the grid at the start of the step are still found with this margin.
    const double max_travel = std::max(0.0, robot.max_wheel_speed) * std::abs(dt);
    constexpr double rounding_slack = 1e-6;

    apply_water(actuation);
    std::vector<RobotId> nearby;
    for (RobotId id = 0; id < m_poses.size(); ++id) {
        if (!m_alive[id])
            continue;
        const Actuation command = id < actuation.size() ? actuation[id] : Actuation{};
        const double left = clamp_wheel_speed(command.left_speed, robot.max_wheel_speed);
        const double right = clamp_wheel_speed(command.right_speed, robot.max_wheel_speed);
        const Pose target = integrate(m_poses[id], left, right, robot.wheel_base, dt);

        const Vec2 from = m_poses[id].position();
        const Vec2 to = target.position();
        nearby.clear();
        m_grid.candidates(from, 2.0 * robot.body_radius + (to - from).norm() + max_travel + rounding_slack, nearby);
        const Obstacles obstacles{m_arena, m_poses, nearby, id, robot.body_radius};
        const Vec2 reached = free_translation(from, to, obstacles);
        m_poses[id] = Pose{reached.x(), reached.y(), target.theta};
    }
    ++m_tick;
    refresh_grid_and_links();
}

void World::place(RobotId id, const Pose& pose)
{
    m_poses.at(id) = Pose{pose.x, pose.y, wrap_angle(pose.theta)};
    refresh_grid_and_links();
}

bool World::at_patch(RobotId id) const
{
    return (m_poses.at(id).position() - m_fire.centre).norm() <= m_fire.radius + m_config.robot.body_radius;
}

void World::apply_water(std::span<const Actuation> actuation)
{
    m_last_water.reset();
    WaterEvent event;
    event.tick = m_tick;
    for (RobotId id = 0; id < m_poses.size(); ++id) {
        const bool on = m_alive[id] && id < actuation.size() && actuation[id].water;
        if (on && !m_water[id]) {
            event.started.push_back(id);
            if (at_patch(id))
                event.at_patch.push_back(id);
        }
        m_water[id] = on;
    }
    if (event.started.empty())
        return;
    // Paper, Section 4.1: only R_est robots starting together put the fire out; together is
    // within fire.shot_window (one tick by default).
    const auto window = static_cast<Tick>(std::llround(m_config.fire.shot_window / m_config.clock.tick));
    while (!m_patch_starts.empty() && m_patch_starts.front().first + window < m_tick)
        m_patch_starts.pop_front();
    for (const RobotId id : event.at_patch)
        m_patch_starts.emplace_back(m_tick, id);
    std::vector<RobotId> together;
    for (const auto& start : m_patch_starts)
        if (std::find(together.begin(), together.end(), start.second) == together.end())
            together.push_back(start.second);
    if (m_fire.burning && together.size() >= static_cast<std::size_t>(m_config.glbs.r_est)) {
        m_fire.burning = false;
        event.put_out = true;
        event.shooters = std::move(together);
    }
    m_last_water = std::move(event);
}

void World::refresh_grid_and_links()
{
    m_grid.rebuild(m_poses);
    refresh_links();
}

void World::refresh_links()
{
    m_links = m_script ? m_script->mask_at(m_tick, m_alive)
                       : compute_links(m_poses, m_alive, m_grid, m_config.comm, m_config.robot.body_radius);
}

void World::script_links(LinkScript script)
{
    m_script = std::move(script);
    refresh_links();
}

} // namespace swarm::world
