#pragma once
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/random_walk.hpp"

#include <limits>

namespace swarm::controller {

/// Goal-directed driving to a reported fire: a proportional heading controller towards a point of
/// the common frame, turning in place when the heading error is large, and turning away from what
/// the front proximity sensors see, then driving straight for a few ticks to get past it before
/// steering back (without that, the robot would turn straight back into the obstacle).
///
/// The point is where the reporter stood when its ground sensors first saw the patch: on the
/// patch's rim, not its centre, and the patch may lie on any side of it. So on reaching the point,
/// or on meeting a robot near it (those at the fire stand there), the navigator searches around
/// it along an outward spiral centred on it, which turns back at the arena's walls, until the
/// caller's ground sensors see black (the caller stops calling it then).
class Navigator {
public:
    enum class State { steer, avoid, escape };

    struct Params {
        double cruise_speed = 0.1;        ///< m/s
        double max_wheel_speed = 0.129;   ///< m/s: commands are scaled to stay within it
        double wheel_base = 0.053;        ///< m
        double tick = 0.1;                ///< s of sim time per step
        double heading_gain = 3.0;        ///< 1/s: turn rate per radian of heading error
        double turn_in_place_error = 1.0; ///< rad: above this heading error, turn in place
        double avoid_threshold = 0.1;     ///< proximity reading above which the robot turns away
        Tick escape_ticks = 5;            ///< straight ticks after an obstacle is clear
        std::array<double, proximity_sensor_count> proximity_angles{}; ///< radians, CCW from heading
        /// m: this close to the point, the search starts. The reporter's centre was about a ground
        /// sensor's offset (3 cm) outside the patch; the heading controller brings the robot
        /// within about this much of a point before it starts circling it.
        double search_start = 0.06;
        /// m: this close to the point, an obstacle ahead starts the search where the robot is:
        /// members that arrived first stand around the point and make it unreachable. Any circle
        /// around a point of the rim smaller than a patch diameter crosses the patch, so the
        /// search may start anywhere within a patch radius.
        double search_when_blocked = 0.3;
        /// m of radius gained per turn of the spiral: less than a patch radius, so the first turns
        /// cross a patch whose rim is at the point wherever it lies, and more than a body
        /// diameter (0.07 m), so consecutive turns pass beside a robot already parked there.
        double search_pitch = 0.1;
        /// m: beyond this radius the spiral starts again near the point. A patch diameter
        /// (0.6 m) covers every patch whose rim passes within search_start of the point; a robot
        /// that got this far was pushed off by others.
        double search_radius = 0.6;
        /// m/s along the spiral of the point the robot follows, below cruise speed so that the
        /// robot keeps up while it curves. The point moves on even when the robot is held up, so
        /// a robot parked on the spiral never stalls the search.
        double search_speed = 0.075;
        double lookahead = 0.05; ///< m: the followed point stays at least this far ahead on the spiral
        /// m: the arena's walls (common frame, centred at the origin) less a body radius and the
        /// proximity range: a robot's centre reaches |x|, |y| up to this without turning away from
        /// a wall. The search follows only points within it.
        double reachable_half_side = std::numeric_limits<double>::infinity();
    };
    static Params params_from(const ScenarioConfig& config);

    explicit Navigator(const Params& params);

    /// One tick towards `target` (m, common frame) from `pose`, given this tick's proximity readings.
    WheelSpeeds step(const Pose& pose, const Vec2& target, const std::array<double, proximity_sensor_count>& proximity);
    /// Back to aiming at the target, as newly built.
    void reset();
    State state() const { return m_state; }
    bool searching() const { return m_searching; }

private:
    WheelSpeeds steer(const Pose& pose, const Vec2& target) const;
    Vec2 search_point(const Pose& pose, const Vec2& target, bool blocked);
    void start_spiral(const Pose& pose, const Vec2& centre, double radius);
    void advance_spiral(double arc);
    Vec2 on_spiral(const Vec2& centre) const;
    bool reachable(const Vec2& q) const;

    Params m_params;
    State m_state = State::steer;
    Tick m_ticks_left = 0; ///< of the escape
    bool m_turn_left = true;
    bool m_searching = false;
    double m_spiral_angle = 0.0;     ///< rad around the target of the followed point
    double m_spiral_radius = 0.0;    ///< m from the target of the followed point
    double m_spiral_direction = 1.0; ///< +1 counter-clockwise, -1 clockwise (after meeting a wall)
};

} // namespace swarm::controller
