// swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]
// One robot, one process. Reads DIR/config.yaml, DIR/keys/robot-K.pem, DIR/genesis.yaml and
// DIR/run-id (swarm-keygen), writes DIR/events/node-K.jsonl.
#include "config/command_line.hpp"
#include "msgs/process.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"
#include "node/dds/node_adapter.hpp"
#include "run/identity.hpp"
#include "run/layout.hpp"
#include "run/run_config.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace {

constexpr const char* usage =
    "usage: swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]\n"
    "  robot K (in [0, swarm.robots)) of the run in DIR, with the run's DIR/config.yaml (a --config or\n"
    "  --set that contradicts it is refused).\n"
    "  Exit: 0 the run finished, 1 error, 2 usage error, 3 the world went away,\n"
    "        4 no world appeared within clock.startup_timeout.\n";

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-node", usage, [&] {
        const auto args = swarm::parse_command_line(argc, argv, {"--id", "--run-dir"});
        (void)args.required("--id");
        const swarm::run::RunDir dir(args.required("--run-dir"));
        const auto config = swarm::run::join_run_config(args, dir);
        const long long id = args.integer("--id", 0, config.swarm.robots - 1);
        const auto robot_id = static_cast<swarm::RobotId>(id);
        const auto genesis = swarm::chain_files::read_genesis_file(dir.genesis().string());
        auto key = swarm::chain_files::read_key_file(dir.key(robot_id).string());
        if (!genesis.sealer_index(key.address()))
            throw std::runtime_error("robot " + std::to_string(id) + "'s key is not a sealer of the genesis");
        const auto scope = swarm::run::run_scope(config, dir);
        std::filesystem::create_directories(dir.events());

        swarm::dds::install_stop_handlers();
        swarm::robot::RobotNode robot(config, genesis, robot_id, std::move(key));
        swarm::node::NodeAdapter node(config, scope, robot, dir.event_log(robot_id).string(),
                                      dir.stats(robot_id).string());
        return static_cast<int>(node.run());
    });
}
