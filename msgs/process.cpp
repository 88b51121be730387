#include "msgs/process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

namespace swarm::dds {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

char g_bus_message[256];
int g_bus_message_size = 0;
// Only async-signal-safe calls: the message was formatted at installation.
extern "C" void on_bus_error(int)
{
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, g_bus_message, g_bus_message_size);
    ::_exit(1);
}
} // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

double process_cpu_seconds()
{
    rusage usage{};
    if (::getrusage(RUSAGE_SELF, &usage) != 0)
        return 0;
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6;
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void end_process(int code)
{
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(code);
}

void install_stop_handlers()
{
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);

    g_bus_message_size = std::snprintf(g_bus_message, sizeof g_bus_message,
                                       "%s: SIGBUS: shared memory ran out under Fast DDS: /dev/shm is full "
                                       "(df /dev/shm; `fastdds shm clean` removes what killed runs left)\n",
                                       program_invocation_short_name);
    if (g_bus_message_size >= static_cast<int>(sizeof g_bus_message))
        g_bus_message_size = sizeof g_bus_message - 1;
    struct sigaction bus {};
    bus.sa_handler = on_bus_error;
    sigemptyset(&bus.sa_mask);
    sigaction(SIGBUS, &bus, nullptr);
}

} // namespace swarm::dds
