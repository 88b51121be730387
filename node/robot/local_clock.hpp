#pragma once
// A robot's own clock (issue 14): what it reads when the swarm has no shared clock
// (clock.drift). A quartz clock is off by an offset since it was set and runs fast or slow by a
// rate error of some ppm: local = offset + world × (1 + rate). Pure, and seeded per robot, so a
// lockstep run stays a function of (config, seed).
#include "common/rng.hpp"
#include "common/robot_io.hpp"
#include "config/scenario.hpp"

#include <cmath>
#include <cstdint>
#include <optional>

namespace swarm::robot {

class LocalClock {
public:
    LocalClock(double offset_s, double rate_ppm) : m_offset(offset_s), m_rate(rate_ppm * 1e-6) {}

    /// Robot `id`'s clock under `clock` (seeded from `seed`); nullopt without clock.drift: the
    /// robot reads the shared clock, world time.
    static std::optional<LocalClock> of(const ClockConfig& clock, std::uint64_t seed, RobotId id)
    {
        if (!clock.drift)
            return std::nullopt;
        Rng rng(seed, rng_stream::clock_base + id);
        const double offset = rng.uniform(-clock.max_offset, clock.max_offset);
        return LocalClock{offset, rng.uniform(-clock.max_rate_error, clock.max_rate_error)};
    }

    /// What the clock reads at world time `world_s`, in s.
    double seconds(double world_s) const { return m_offset + world_s * (1.0 + m_rate); }
    /// The same in whole milliseconds, as block timestamps are; never before 0 (the genesis).
    std::uint64_t ms(double world_s) const
    {
        const long long t = std::llround(seconds(world_s) * 1000.0);
        return t > 0 ? static_cast<std::uint64_t>(t) : 0;
    }
    double offset() const { return m_offset; }
    double rate_ppm() const { return m_rate * 1e6; }

private:
    double m_offset = 0.0; ///< s
    double m_rate = 0.0;   ///< fraction: 1e-6 per ppm
};

} // namespace swarm::robot
