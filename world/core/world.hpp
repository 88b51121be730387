#pragma once
// The world's pure core: arena, e-puck bodies, sensors, link mask and fire.
// No clock, no I/O: the adapter calls step() once per tick, in ARGoS's phase order
// (sense → control happens outside → act + physics in step()).
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "world/core/link_mask.hpp"

#include <span>
#include <vector>

namespace swarm::world {

struct FirePatch {
    Vec2 centre{0.0, 0.0};
    double radius = 0.0;
    bool burning = true;
};

class World {
public:
    /// Places the fire patch and then N robots at random (Rng streams rng_stream::fire and
    /// rng_stream::placement of config.seed), robots without overlap, off the fire patch and
    /// inside the walls. Throws std::invalid_argument if they cannot be placed.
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
    void step(std::span<const Actuation> actuation);
};

} // namespace swarm::world
