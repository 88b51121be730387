#pragma once
// The wall clock a driver paces realtime ticks and timeouts on, behind an interface: the
// programs use the steady clock; a test gives a clock it moves itself, so that realtime pacing
// is checked without waiting on the machine. Cores take no clock at all.
#include <chrono>
#include <thread>

namespace swarm {

class Clock {
public:
    using time_point = std::chrono::steady_clock::time_point;
    using duration = std::chrono::steady_clock::duration;

    virtual ~Clock() = default;
    virtual time_point now() const = 0;
    /// Returns at `t` or later.
    virtual void sleep_until(time_point t) = 0;

    double seconds_since(time_point start) const { return std::chrono::duration<double>(now() - start).count(); }
};

/// The machine's monotonic clock.
class SteadyClock final : public Clock {
public:
    time_point now() const override { return std::chrono::steady_clock::now(); }
    void sleep_until(time_point t) override { std::this_thread::sleep_until(t); }
};

/// The process's steady clock, for the programs.
inline Clock& steady_clock()
{
    static SteadyClock clock;
    return clock;
}

} // namespace swarm
