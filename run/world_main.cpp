// swarm-world [--config FILE] [--set key=value ...] (--run-dir DIR | --write-config FILE) [--links FILE]
// The one world process: owns the clock, the arena, every body and the fire.
#include "config/command_line.hpp"
#include "config/doubts.hpp"
#include "msgs/process.hpp"
#include "run/claim.hpp"
#include "run/identity.hpp"
#include "run/layout.hpp"
#include "run/run_config.hpp"
#include "world/core/world.hpp"
#include "world/dds/world_adapter.hpp"
#include "world/dds/world_summary.hpp"
#include "world/io/arena_file.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"

#include <cstdio>
#include <exception>
#include <string>

namespace {

constexpr const char* usage =
    "usage: swarm-world [--config FILE] [--set key=value ...] --run-dir DIR [--links FILE]\n"
    "                   [--interface ADDR [--peers A,B,...]] [--start-when FILE]\n"
    "       swarm-world [--config FILE] [--set key=value ...] --write-config FILE [--links FILE]\n"
    "       swarm-world [--config FILE] [--set key=value ...] --print KEY\n"
    "  the world of the run in DIR, with the run's DIR/config.yaml (a --config or --set that contradicts\n"
    "  it is refused), on domain dds.domain (auto: the one DIR/run-id names); --interface and --peers\n"
    "  spread a swarm over hosts: this host's IPv4 address and every host's (UDP only; under\n"
    "  dds.discovery: server, --interface alone: the world is the discovery server, on ADDR);\n"
    "  --start-when: the first tick waits, once every node is up, until FILE exists (swarm-monitor\n"
    "  record --matched-file: a recording from tick 0);\n"
    "  or validate --config (default: the shipped config/default.yaml), --set and --links, write the\n"
    "  effective config and exit; or print the effective value of KEY (e.g. swarm.robots) and exit.\n"
    "  Exit: 0 done, 1 error (also: not every node came up, or FILE did\n"
    "  not appear, within clock.startup_timeout), 2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-world", usage, [&] {
        const auto args = swarm::parse_command_line(
            argc, argv,
            {"--run-dir", "--write-config", "--print", "--links", "--interface", "--peers", "--start-when"});
        if (args.options.contains("--print")) {
            // launch/swarm.sh asks for a run's values so, rather than reading YAML itself.
            for (const char* other :
                 {"--run-dir", "--write-config", "--links", "--interface", "--peers", "--start-when"})
                if (args.options.contains(other))
                    throw swarm::UsageError(std::string("--print takes only --config and --set, not ") + other);
            const std::string key = args.option("--print");
            const auto value = swarm::config_value(args.load(), key);
            if (!value)
                throw swarm::UsageError("--print: '" + key + "' is no key of the config (e.g. swarm.robots)");
            std::printf("%s\n", value->c_str());
            return 0;
        }
        const bool write_only = args.options.contains("--write-config");
        // A live world writes into its run directory only: never into the CWD by default.
        if (!write_only)
            (void)args.required("--run-dir");
        else if (args.options.contains("--run-dir") || args.options.contains("--interface") ||
                 args.options.contains("--peers") || args.options.contains("--start-when"))
            throw swarm::UsageError("--write-config takes no --run-dir, --interface, --peers or --start-when");
        const swarm::run::RunDir dir(args.option("--run-dir"));
        const std::string links_file = args.option("--links");
        if (write_only) {
            // launch/swarm.sh validates a run's config so: what it cannot do is said before it starts.
            const auto config = args.load();
            // A run's config.yaml: the run was made with it.
            const std::filesystem::path file(args.option("--write-config"));
            const swarm::run::RunDir beside(file.parent_path());
            if (file.filename() == beside.config().filename() && beside.is_a_run())
                throw swarm::UsageError(file.string() + " is a run's config: its run was made with it");
            for (const auto& doubt : swarm::glbs_doubts(config))
                std::fprintf(stderr, "swarm-world: warning: %s\n", doubt.c_str());
            if (!links_file.empty()) // checked against the config's swarm before any run starts
                (void)swarm::world::read_link_script(links_file, static_cast<std::size_t>(config.swarm.robots));
            swarm::write_config_file(args.option("--write-config"), config);
            return 0;
        }
        const auto config = swarm::run::join_run_config(args, dir);
        swarm::run::refuse_own_output(dir, {dir.trace(), dir.fire_log(), dir.world_summary()}, "a world");

        const auto scope = swarm::run::run_scope(config, dir, args);
        swarm::dds::install_stop_handlers();
        swarm::world::World world(config);
        if (!links_file.empty())
            world.script_links(swarm::world::read_link_script(links_file, world.robot_count()));
        swarm::world::write_arena(dir.arena().string(), world);
        swarm::world::TraceWriter trace(dir.trace().string());
        swarm::world::FireLog fire_log(dir.fire_log().string());
        swarm::world::WorldAdapter adapter(config, scope, world, trace, fire_log);
        std::fprintf(stderr, "swarm-world: %d robots, %.1f s of sim time, %s clock, run %s on domain %d\n",
                     config.swarm.robots, config.clock.duration,
                     config.clock.mode == swarm::ClockMode::lockstep ? "lockstep" : "realtime", scope.id.c_str(),
                     scope.domain);
        const auto summary = adapter.run(args.option("--start-when"));
        trace.close();
        fire_log.close();
        swarm::world::write_summary(dir.world_summary().string(), summary);
        std::fprintf(stderr, "swarm-world: %llu ticks in %.2f wall s%s\n",
                     static_cast<unsigned long long>(summary.ticks), summary.wall_seconds,
                     summary.interrupted ? " (interrupted)" : "");
        swarm::dds::end_process(0); // every file is closed: no DDS teardown (msgs/process.hpp)
    });
}
