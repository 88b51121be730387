#include "msgs/process.hpp"

#include <csignal>

namespace swarm::dds {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }
} // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

void install_stop_handlers()
{
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

} // namespace swarm::dds
