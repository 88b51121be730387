#pragma once
#include "common/rng.hpp"
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/avoidance.hpp"

namespace swarm::controller {

/// Wheel speeds in m/s.
struct WheelSpeeds {
    double left = 0.0;
    double right = 0.0;
    friend bool operator==(const WheelSpeeds&, const WheelSpeeds&) = default;
};

/// The lab's exploration behaviour: straight legs of exponential length, random turns in place,
/// and turning away from anything the front proximity sensors see.
class RandomWalk {
public:
    enum class State { straight, turn, avoid };

    struct Params {
        double cruise_speed = 0.1;
        Tick mean_leg_ticks = 40;
        Tick max_turn_ticks = 8;
        double avoid_threshold = 0.1;
        std::array<double, proximity_sensor_count> proximity_angles{}; ///< radians, CCW from heading
    };
    static Params params_from(const ScenarioConfig& config);

    RandomWalk(const Params& params, Rng rng);

    /// One tick of the walk, given this tick's proximity readings and anything else the robot
    /// must turn away from as from an obstacle (`also`, e.g. the fire patch under its ground sensors).
    WheelSpeeds step(const std::array<double, proximity_sensor_count>& proximity, const FrontObstacle& also = {});
    State state() const { return m_state; }

private:
    void start_leg();
    void start_turn();

    Params m_params;
    Rng m_rng;
    State m_state = State::straight;
    Tick m_ticks_left = 0; ///< in the current leg or turn
    bool m_turn_left = true;
};

} // namespace swarm::controller
