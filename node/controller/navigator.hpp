#pragma once
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/random_walk.hpp"

namespace swarm::controller {

/// Goal-directed driving: a proportional heading controller towards a point of the common frame,
/// turning in place when the heading error is large, and turning away from what the front
/// proximity sensors see, then driving straight for a few ticks to get past it before steering
/// back (without that, the robot would turn straight back into the obstacle).
class Navigator {
public:
    enum class State { steer, avoid, escape };

    struct Params {
        double cruise_speed = 0.1;        ///< m/s
        double max_wheel_speed = 0.129;   ///< m/s: commands are scaled to stay within it
        double wheel_base = 0.053;        ///< m
        double heading_gain = 3.0;        ///< 1/s: turn rate per radian of heading error
        double turn_in_place_error = 1.0; ///< rad: above this heading error, turn in place
        double avoid_threshold = 0.1;     ///< proximity reading above which the robot turns away
        Tick escape_ticks = 5;            ///< straight ticks after an obstacle is clear
        std::array<double, proximity_sensor_count> proximity_angles{}; ///< radians, CCW from heading
    };
    static Params params_from(const ScenarioConfig& config);

    explicit Navigator(const Params& params);

    /// One tick towards `target` (m, common frame) from `pose`, given this tick's proximity readings.
    WheelSpeeds step(const Pose& pose, const Vec2& target,
                     const std::array<double, proximity_sensor_count>& proximity);
    State state() const { return m_state; }

private:
    WheelSpeeds steer(const Pose& pose, const Vec2& target) const;

    Params m_params;
    State m_state = State::steer;
    Tick m_ticks_left = 0; ///< of the escape
    bool m_turn_left = true;
};

} // namespace swarm::controller
