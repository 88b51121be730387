// swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]
// One robot, one process. Reads DIR/keys/robot-K.pem and DIR/genesis.yaml (swarm-keygen), writes
// DIR/events/node-K.jsonl.
#include "config/loader.hpp"
#include "msgs/process.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"
#include "node/dds/node_adapter.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace {

void usage()
{
    std::fprintf(stderr, "usage: swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]\n");
}

} // namespace

int main(int argc, char** argv)
{
    try {
        std::string config_path = "config/default.yaml";
        std::string run_dir;
        std::vector<swarm::ConfigOverride> overrides;
        long id = -1;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            const bool has_value = i + 1 < argc;
            if (arg == "--id" && has_value)
                id = std::stol(argv[++i]);
            else if (arg == "--config" && has_value)
                config_path = argv[++i];
            else if (arg == "--run-dir" && has_value)
                run_dir = argv[++i];
            else if (arg == "--set" && has_value)
                overrides.push_back(swarm::parse_override(argv[++i]));
            else {
                usage();
                return 2;
            }
        }
        const auto config = swarm::load_config(config_path, overrides);
        if (id < 0 || id >= config.swarm.robots || run_dir.empty()) {
            usage();
            std::fprintf(stderr, "swarm-node: --id must be in [0, %d) and --run-dir given\n", config.swarm.robots);
            return 2;
        }
        const auto robot_id = static_cast<swarm::RobotId>(id);
        const auto genesis = swarm::chain_files::read_genesis_file(run_dir + "/genesis.yaml");
        auto key = swarm::chain_files::read_key_file(run_dir + "/keys/robot-" + std::to_string(id) + ".pem");
        if (!genesis.sealer_index(key.address()))
            throw std::runtime_error("robot " + std::to_string(id) + "'s key is not a sealer of the genesis");
        std::filesystem::create_directories(run_dir + "/events");

        swarm::dds::install_stop_handlers();
        swarm::robot::RobotNode robot(config, genesis, robot_id, std::move(key));
        swarm::node::NodeAdapter node(config, robot, run_dir + "/events/node-" + std::to_string(id) + ".jsonl");
        return static_cast<int>(node.run());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-node: %s\n", e.what());
        return 1;
    }
}
