#pragma once
// Process-level edges shared by the mains: stop on SIGINT/SIGTERM, and one clear error message.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <type_traits>

namespace swarm::dds {

/// Set by SIGINT or SIGTERM after install_stop_handlers().
const std::atomic<bool>& stop_requested();
/// SIGINT and SIGTERM ask the process to stop; SIGBUS, which Fast DDS's shared-memory transport
/// raises when /dev/shm fills up under it, ends it with exit 1 and a message that names /dev/shm
/// instead of a silent death.
void install_stop_handlers();

/// Ends the process with `code` once its files are flushed and closed, without destroying its
/// DDS entities (issue 24). Fast DDS 2.9.1 asserts in a process that receives a peer's goodbye
/// (DATA(p[UD]), sent from ~BuiltinProtocols inside delete_participant) while the peer's lease
/// timer is running: PDPListener → PDP::remove_remote_participant cancels the timer, which a
/// running TimedEventImpl ignores, and clears the proxy's GUID; the callback then gets the PDP
/// mutex and PDP.cpp:1140 asserts GUID_t::unknown() != remote_participant->m_guid. No order of
/// deleting our own entities stops that, since the event thread stops only inside our own
/// delete_participant. A participant that is never deleted says no goodbye: its peers drop it when
/// its lease ends, inside the timer itself. Its shared-memory files stay for launch/swarm.sh's
/// clean-up (`fastdds shm clean` after a process run by hand).
[[noreturn]] void end_process(int code);

/// CPU seconds (user + system) this process has used so far, all its threads (getrusage).
double process_cpu_seconds();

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
    /// Runs `fn` under the lock, then wakes the waiter. An `fn` that returns bool wakes it only
    /// when it returns true: a sample that cannot end the wait (a tick whose readings are not here
    /// yet, one acknowledgement of many) costs the waiting thread no wake-up, which on 2 cores was
    /// a large share of a tick's CPU (issue 25).
    template <class Fn> void post(Fn&& fn)
    {
        bool wake = true;
        {
            std::lock_guard lock(m_mutex);
            if constexpr (std::is_same_v<decltype(fn()), bool>)
                wake = fn();
            else
                fn();
        }
        if (wake)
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
