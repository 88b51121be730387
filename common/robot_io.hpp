#pragma once
// What one robot senses and commands in one tick: the controller's whole view of its body
// (ARGoS habit: the controller sees sensor and actuator values, not the simulator or DDS).
#include "common/geometry.hpp"

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace swarm {

using RobotId = std::uint32_t;
using Tick = std::uint64_t;

inline constexpr std::size_t proximity_sensor_count = 8;
inline constexpr std::size_t ground_sensor_count = 3;

/// One range-and-bearing reading: a linked neighbour, seen from the receiver.
struct RabReading {
    RobotId id = 0;
    double range = 0.0;   ///< metres, centre to centre
    double bearing = 0.0; ///< radians in the receiver's frame, counter-clockwise from its heading
    friend bool operator==(const RabReading&, const RabReading&) = default;
};

struct SensorReadings {
    Tick tick = 0;
    Pose pose; ///< in the common frame (the paper's assumption iii)
    /// 0 = nothing within range, rising linearly to 1 at contact; ordered as robot.proximity_angles_deg.
    std::array<double, proximity_sensor_count> proximity{};
    /// 1 = white floor, 0 = black (the fire patch); ordered as robot.ground_sensors.
    std::array<double, ground_sensor_count> ground{};
    std::vector<RabReading> neighbours; ///< sorted by id
    friend bool operator==(const SensorReadings&, const SensorReadings&) = default;
};

/// The controller's top-level behaviour, shown to monitors and written to the trace.
enum class Behaviour : std::uint8_t {
    detect_fire = 0, ///< random walk with obstacle avoidance
    navigate_to_fire = 1,
    at_fire = 2,
    extinguish = 3,
    done = 4,
};

inline std::string_view to_string(Behaviour b)
{
    switch (b) {
    case Behaviour::detect_fire: return "detect_fire";
    case Behaviour::navigate_to_fire: return "navigate_to_fire";
    case Behaviour::at_fire: return "at_fire";
    case Behaviour::extinguish: return "extinguish";
    case Behaviour::done: return "done";
    }
    return "unknown";
}

struct Actuation {
    double left_speed = 0.0;  ///< m/s at the wheel
    double right_speed = 0.0; ///< m/s at the wheel
    bool water = false;
    Behaviour behaviour = Behaviour::detect_fire;
    friend bool operator==(const Actuation&, const Actuation&) = default;
};

} // namespace swarm
