// swarm-node --id K [--config FILE] [--set key=value ...]: one robot, one process.
#include "config/loader.hpp"
#include "msgs/process.hpp"
#include "node/dds/node_adapter.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

void usage()
{
    std::fprintf(stderr, "usage: swarm-node --id K [--config FILE] [--set key=value ...]\n");
}

} // namespace

int main(int argc, char** argv)
{
    try {
        std::string config_path = "config/default.yaml";
        std::vector<swarm::ConfigOverride> overrides;
        long id = -1;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            const bool has_value = i + 1 < argc;
            if (arg == "--id" && has_value)
                id = std::stol(argv[++i]);
            else if (arg == "--config" && has_value)
                config_path = argv[++i];
            else if (arg == "--set" && has_value)
                overrides.push_back(swarm::parse_override(argv[++i]));
            else {
                usage();
                return 2;
            }
        }
        const auto config = swarm::load_config(config_path, overrides);
        if (id < 0 || id >= config.swarm.robots) {
            std::fprintf(stderr, "swarm-node: --id must be in [0, %d)\n", config.swarm.robots);
            return 2;
        }
        swarm::dds::install_stop_handlers();
        swarm::node::NodeAdapter node(config, static_cast<swarm::RobotId>(id));
        return static_cast<int>(node.run());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-node: %s\n", e.what());
        return 1;
    }
}
