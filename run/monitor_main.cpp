// swarm-monitor --run-dir DIR [--seconds S]
// A passive participant: joins the running swarm of a run directory (loopback only) and prints, once per
// second of sim time, the tick, what the robots are doing, the fire, and the chain traffic it
// saw (every robot's partition). Reads only; sends nothing.
#include "SwarmPubSubTypes.h"
#include "common/robot_io.hpp"
#include "config/command_line.hpp"
#include "config/loader.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "run/identity.hpp"

#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

struct Seen {
    std::mutex mutex;
    std::optional<swarm_msgs::WorldState> world;
    std::uint64_t chain_messages = 0;
    std::map<int, std::uint64_t> chain_by_kind;
};

const char* kind_name(int k)
{
    static const char* names[] = {"status", "block", "tx", "get_blocks", "blocks"};
    return k >= 0 && k < 5 ? names[k] : "?";
}

constexpr const char* usage =
    "usage: swarm-monitor --run-dir DIR [--seconds S]\n"
    "  joins the running swarm of the run in DIR (its config.yaml and run-id say where) and prints\n"
    "  what it does once per sim second, for S wall s (in [0, 1000000]; 0, the default: until the\n"
    "  world goes away or Ctrl-C). Exit: 0 done, 1 error, 2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    using namespace swarm;
    std::string run_dir;
    double seconds = 0; // 0: until Ctrl-C
    // The monitor takes the run's own scenario: --config and --set are not among its options.
    const int parsed = run_tool("swarm-monitor", usage, [&] {
        const auto args =
            parse_command_line(argc, argv, CommandLineSpec{.options = {"--run-dir", "--seconds"}, .scenario = false});
        run_dir = args.required("--run-dir");
        seconds = args.number("--seconds", 0.0, 1e6, 0.0);
        return -1;
    });
    if (parsed != -1)
        return parsed;
    try {
        const swarm::run::RunDir dir(run_dir);
        const auto config = load_config(dir.config().string());
        const int robots = config.swarm.robots; // it sizes unicast discovery
        swarm::dds::install_stop_handlers();
        Seen seen;
        // A participant id above every robot's (robot k is k + 1), so the swarm's probes find it.
        swarm::dds::Participant participant(swarm::dds::ParticipantOptions{
            swarm::run::run_scope(config, dir), "swarm-monitor", robots + 3, robots + 8, robots + 2});
        swarm::dds::Reader<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType> world(
            participant, topics::world, swarm::dds::TopicQos{}, [&](swarm_msgs::WorldState&& w) {
                std::lock_guard lock(seen.mutex);
                seen.world = std::move(w);
            });
        swarm::dds::Reader<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType> chain(
            participant, topics::chain, swarm::dds::TopicQos::chain_observer(), [&](swarm_msgs::ChainMessage&& m) {
                std::lock_guard lock(seen.mutex);
                ++seen.chain_messages;
                ++seen.chain_by_kind[m.kind()];
            });
        const auto start = swarm::dds::WallClock::now();
        std::uint64_t last_second = ~0ULL;
        while (!swarm::dds::stop_requested() && (seconds <= 0 || swarm::dds::seconds_since(start) < seconds)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            std::lock_guard lock(seen.mutex);
            if (!seen.world)
                continue;
            // The world's last sample is printed before leaving when the world goes away.
            const bool world_gone = world.matched() == 0;
            const auto second = static_cast<std::uint64_t>(seen.world->sim_time());
            if (second == last_second) {
                if (world_gone)
                    break;
                continue;
            }
            last_second = second;
            std::map<std::string_view, int> behaviours;
            for (const auto& r : seen.world->robots())
                ++behaviours[r.alive() ? to_string(static_cast<Behaviour>(r.behaviour())) : "dead"];
            std::printf("tick %llu  t %.1f s  fire %s ", static_cast<unsigned long long>(seen.world->tick()),
                        seen.world->sim_time(), seen.world->fire().burning() ? "burning" : "out");
            for (const auto& [name, count] : behaviours)
                std::printf(" %.*s=%d", static_cast<int>(name.size()), name.data(), count);
            std::printf("  chain msgs %llu (", static_cast<unsigned long long>(seen.chain_messages));
            for (const auto& [kind, count] : seen.chain_by_kind)
                std::printf(" %s=%llu", kind_name(kind), static_cast<unsigned long long>(count));
            std::printf(" )\n");
            std::fflush(stdout);
            if (world_gone)
                break;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-monitor: %s\n", e.what());
        return 1;
    }
}
