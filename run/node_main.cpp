// swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]
// One robot, one process. Reads DIR/config.yaml, DIR/keys/robot-K.pem, DIR/genesis.yaml and
// DIR/run-id (swarm-keygen), writes DIR/events/node-K.jsonl and DIR/chain/node-K.blocks. Started
// again with the same command line after its process died (issue 10), it finds its event log: it
// restores its chain from the block store and rejoins the run, unless the world has declared its
// robot dead (exit 5).
#include "common/file_error.hpp"
#include "config/command_line.hpp"
#include "msgs/process.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain_files/block_store.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"
#include "node/dds/node_adapter.hpp"
#include "run/identity.hpp"
#include "run/layout.hpp"
#include "run/run_config.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

namespace {

constexpr const char* usage =
    "usage: swarm-node --id K --run-dir DIR [--config FILE] [--set key=value ...]\n"
    "  robot K (in [0, swarm.robots)) of the run in DIR, with the run's DIR/config.yaml (a --config or\n"
    "  --set that contradicts it is refused).\n"
    "  Started again in a run where it ran before (its event log exists), it restores its chain from\n"
    "  its block store and rejoins, appending to its files.\n"
    "  Exit: 0 the run finished, 1 error, 2 usage error, 3 the world went away,\n"
    "        4 no world appeared within clock.startup_timeout,\n"
    "        5 restarted after the world declared the robot dead (its files are left untouched).\n";

/// A robot whose event log exists ran before in this run: its chain comes back from its block
/// store (read, not changed yet), every block validated again. A stored block the chain refuses
/// is an error, not a block to drop: the store is then not this robot's chain.
swarm::node::Restart restore(swarm::robot::RobotNode& robot, const std::string& path,
                             const swarm::chain::Genesis& genesis)
{
    const auto stored = swarm::chain_files::read_block_store(path, swarm::chain::genesis_hash(genesis));
    const auto who = "swarm-node " + std::to_string(robot.id());
    if (stored.torn_bytes != 0)
        std::fprintf(stderr, "%s: block store %s: ignoring a torn tail of %zu bytes at byte %zu (%s)\n", who.c_str(),
                     path.c_str(), stored.torn_bytes, stored.valid_bytes, stored.torn_reason.c_str());
    if (const auto failure = robot.restore(stored.blocks))
        throw swarm::FileError("block store " + path + ": " + swarm::sync::to_string(*failure) +
                               " when restored: not this robot's chain");
    const auto& tree = robot.chain().tree();
    std::fprintf(stderr, "%s: restarting: reloaded %zu blocks from %s (height %llu, head %s)\n", who.c_str(),
                 stored.blocks.size(), path.c_str(), static_cast<unsigned long long>(tree.height()),
                 swarm::chain::short_hex(tree.head_hash()).c_str());
    return {stored.blocks.size(), stored.valid_bytes};
}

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
        std::filesystem::create_directories(dir.chain());

        swarm::dds::install_stop_handlers();
        swarm::robot::RobotNode robot(config, genesis, robot_id, std::move(key));
        const swarm::node::NodeFiles files{dir.event_log(robot_id).string(), dir.stats(robot_id).string(),
                                           dir.block_store(robot_id).string()};
        std::optional<swarm::node::Restart> restart;
        if (std::filesystem::exists(files.event_log))
            restart = restore(robot, files.block_store, genesis);
        swarm::node::NodeAdapter node(config, scope, robot, files, restart);
        return static_cast<int>(node.run());
    });
}
