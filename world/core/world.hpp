#pragma once
// The world's pure core: arena, e-puck bodies, sensors, link mask and fire.
// No clock, no I/O: the adapter calls step() once per tick, in ARGoS's phase order
// (sense → control happens outside → act + physics in step()).
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "world/core/arena.hpp"
#include "world/core/fire_patch.hpp"
#include "world/core/link_mask.hpp"
#include "world/core/link_script.hpp"
#include "world/core/spatial_grid.hpp"

#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace swarm::world {

class World {
public:
    /// Places the fire patch and then N robots at random (Rng streams rng_stream::fire and
    /// rng_stream::placement of config.seed), robots without overlap, off the fire patch and
    /// inside the walls. Throws std::invalid_argument with place_fire's or place_robots's reason
    /// if they cannot be placed.
    explicit World(const ScenarioConfig& config);

    std::size_t robot_count() const;
    Tick tick() const;
    double sim_time() const; ///< tick × config.clock.tick
    const Pose& pose(RobotId id) const;
    const FirePatch& fire() const;
    double arena_half_side() const;

    /// What robot `id` senses now (tick()).
    SensorReadings sense(RobotId id) const;

    /// The link mask now: pairs within comm range, alive, with a clear line of sight.
    const LinkMask& links() const;

    /// A dead robot keeps its body (an obstacle) but loses its links and stops moving.
    void set_alive(RobotId id, bool alive);
    bool alive(RobotId id) const;

    /// Applies one actuation per robot (index = id) for one tick and advances tick() by one.
    /// Wheel speeds are clamped to robot.max_wheel_speed. Robots never overlap one another or a wall.
    /// Robots without an actuation (span too short) get zero speed; extra entries are ignored.
    void step(std::span<const Actuation> actuation);

    /// The water of the last step(), if some robot turned it on then. The fire goes out iff at
    /// least glbs.r_est robots at the patch turn their water on in the same tick (the paper's
    /// group-level requirement: a synchronous shot), or within fire.shot_window of one another.
    const std::optional<WaterEvent>& last_water() const { return m_last_water; }
    /// A robot is at the patch when its body overlaps the fire disc.
    bool at_patch(RobotId id) const;

    /// Puts robot `id` at `pose` (theta wrapped to [−π, π)), for tests and scripted scenes;
    /// recomputes the link mask.
    /// Not checked against overlap: the caller keeps bodies apart and inside the walls.
    void place(RobotId id, const Pose& pose);

    /// From now on the link mask follows `script` instead of range and line of sight (tests and
    /// experiments that need partitions at given ticks). Range-and-bearing readings follow it.
    void script_links(LinkScript script);

private:
    void apply_water(std::span<const Actuation> actuation);
    void refresh_grid_and_links();
    void refresh_links();

    ScenarioConfig m_config;
    Arena m_arena;
    FirePatch m_fire;
    std::vector<Pose> m_poses;
    std::vector<bool> m_alive;
    Tick m_tick = 0;
    SpatialGrid m_grid; ///< indexes m_poses; rebuilt whenever a pose changes
    LinkMask m_links;   ///< of m_poses and m_alive; recomputed whenever either changes
    std::optional<LinkScript> m_script;
    std::vector<bool> m_water; ///< each robot's water in the last step
    std::optional<WaterEvent> m_last_water;
    /// Water turned on at the patch within fire.shot_window of now: (tick, robot), oldest first.
    std::deque<std::pair<Tick, RobotId>> m_patch_starts;
};

} // namespace swarm::world
