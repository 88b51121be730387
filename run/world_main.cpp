// swarm-world [--config FILE] [--set key=value ...] [--run-dir DIR] [--write-config FILE]
// The one world process: owns the clock, the arena, every body and the fire.
#include "config/command_line.hpp"
#include "msgs/process.hpp"
#include "run/layout.hpp"
#include "world/core/world.hpp"
#include "world/dds/world_adapter.hpp"
#include "world/dds/world_summary.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"

#include <cstdio>
#include <exception>
#include <string>

namespace {

void usage()
{
    std::fprintf(stderr, "usage: swarm-world [--config FILE] [--set key=value ...] [--run-dir DIR] [--links FILE]\n"
                         "                   [--write-config FILE]   (validate, write the effective config, exit)\n");
}

} // namespace

int main(int argc, char** argv)
{
    try {
        const auto args = swarm::parse_command_line(argc, argv, {"--run-dir", "--write-config", "--links"});
        const swarm::run::RunDir dir(args.option("--run-dir", "."));
        const std::string write_config = args.option("--write-config");
        const std::string links_file = args.option("--links");
        const auto config = args.load();
        if (!write_config.empty()) {
            swarm::write_config_file(write_config, config);
            return 0;
        }

        swarm::dds::install_stop_handlers();
        swarm::world::World world(config);
        if (!links_file.empty())
            world.script_links(swarm::world::read_link_script(links_file, world.robot_count()));
        swarm::world::TraceWriter trace(dir.trace().string());
        swarm::world::FireLog fire_log(dir.fire_log().string());
        swarm::world::WorldAdapter adapter(config, world, trace, fire_log);
        std::fprintf(stderr, "swarm-world: %d robots, %.1f s of sim time, %s clock, domain %d\n", config.swarm.robots,
                     config.clock.duration, config.clock.mode == swarm::ClockMode::lockstep ? "lockstep" : "realtime",
                     config.dds.domain);
        const auto summary = adapter.run();
        trace.close();
        fire_log.close();
        swarm::world::write_summary(dir.world_summary().string(), summary);
        std::fprintf(stderr, "swarm-world: %llu ticks in %.2f wall s%s\n",
                     static_cast<unsigned long long>(summary.ticks), summary.wall_seconds,
                     summary.interrupted ? " (interrupted)" : "");
        return 0;
    } catch (const swarm::UsageError& e) {
        std::fprintf(stderr, "swarm-world: %s\n", e.what());
        usage();
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-world: %s\n", e.what());
        return 1;
    }
}
