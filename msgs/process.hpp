#pragma once
// Process-level edges shared by the mains: stop on SIGINT/SIGTERM, and one clear error message.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace swarm::dds {

/// Set by SIGINT or SIGTERM after install_stop_handlers().
const std::atomic<bool>& stop_requested();
/// SIGINT and SIGTERM ask the process to stop; SIGBUS, which Fast DDS's shared-memory transport
/// raises when /dev/shm fills up under it, ends it with exit 1 and a message that names /dev/shm
/// instead of a silent death.
void install_stop_handlers();

/// Wall-clock helpers for the adapters (cores never see a clock).
using WallClock = std::chrono::steady_clock;
inline double seconds_since(WallClock::time_point start)
{
    return std::chrono::duration<double>(WallClock::now() - start).count();
}

/// A mutex and condition variable for "a listener enqueued something; the main loop waits".
/// Waits are bounded so that the loop re-checks stop_requested() promptly.
class Mailbox {
public:
    template <class Fn> void post(Fn&& fn)
    {
        {
            std::lock_guard lock(m_mutex);
            fn();
        }
        m_cv.notify_all();
    }
    /// Waits until pred() (called under the lock) holds or `timeout_s` passes; returns pred().
    template <class Pred> bool wait(double timeout_s, Pred pred)
    {
        std::unique_lock lock(m_mutex);
        return m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s), pred);
    }
    std::mutex& mutex() { return m_mutex; }

private:
    std::mutex m_mutex;
    std::condition_variable m_cv;
};

} // namespace swarm::dds
