// swarm-node (--id K | --ids A-B) --run-dir DIR [--config FILE] [--set key=value ...]
// One robot, one process; or robots A to B in one process (issue 11), each with its own keys,
// chain, controller, files and DDS endpoints on the process's one participant, in a thread of its
// own. Reads DIR/config.yaml, DIR/keys/robot-K.pem, DIR/genesis.yaml and
// DIR/run-id (swarm-keygen), writes DIR/events/node-K.jsonl and DIR/chain/node-K.blocks. Started
// again with the same command line after its process died (issue 10), it finds its event log: it
// restores its chain from the block store and rejoins the run, unless the world has declared its
// robot dead (exit 5).
#include "common/file_error.hpp"
#include "config/command_line.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain_files/block_store.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"
#include "node/dds/node_adapter.hpp"
#include "run/identity.hpp"
#include "run/layout.hpp"
#include "run/robots.hpp"
#include "run/run_config.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr const char* usage =
    "usage: swarm-node (--id K | --ids A-B) --run-dir DIR\n"
    "                  [--interface ADDR (--peers A,B,... | --discovery-server ADDR[:PORT])]\n"
    "                  [--config FILE] [--set key=value ...]\n"
    "  robot K (in [0, swarm.robots)), or robots A to B in one process, of the run in DIR, with the\n"
    "  run's DIR/config.yaml (a --config or --set that contradicts it is refused). --interface and\n"
    "  --peers spread a swarm over hosts: this host's IPv4 address and every host's (UDP only); under\n"
    "  dds.discovery: server, --discovery-server replaces --peers: the world's address and the port\n"
    "  its log names (\"discovery: SERVER on ADDR:PORT\"; default: the domain's).\n"
    "  Started again in a run where it ran before (its event log exists), it restores its chain from\n"
    "  its block store and rejoins, appending to its files.\n"
    "  Exit (the first robot's that did not finish): 0 the run finished, 1 error, 2 usage error,\n"
    "        3 the world went away,\n"
    "        4 no world appeared within clock.startup_timeout,\n"
    "        5 restarted after the world declared the robot dead (its files are left untouched).\n";

/// A robot whose event log exists ran before in this run: its chain comes back from its block
/// store (read, not changed yet), every block validated again. A stored block the chain refuses
/// is an error, not a block to drop: the store is then not this robot's chain.
swarm::node::Restart restore(swarm::robot::RobotNode& robot, const swarm::node::NodeFiles& files,
                             const swarm::chain::Genesis& genesis)
{
    const auto& path = files.block_store;
    const auto stored = swarm::chain_files::read_block_store(path, {swarm::chain::genesis_hash(genesis), files.run_id});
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

/// The robots this process holds: `--id K`, or `--ids A-B` (A <= B), within the swarm.
std::vector<swarm::RobotId> robots_of(const swarm::CommandLine& args, const swarm::ScenarioConfig& config)
{
    const long long last = config.swarm.robots - 1;
    if (args.options.contains("--id") == args.options.contains("--ids"))
        throw swarm::UsageError("give --id K or --ids A-B (robots A to B in one process)");
    long long first = 0, final = 0;
    if (args.options.contains("--id")) {
        first = final = args.integer("--id", 0, last);
    } else {
        const std::string range = args.option("--ids");
        const auto dash = range.find('-');
        if (dash == std::string::npos)
            throw swarm::UsageError("--ids: '" + range + "' is not a range A-B");
        first = swarm::parse_integer("--ids", range.substr(0, dash), 0, last);
        final = swarm::parse_integer("--ids", range.substr(dash + 1), first, last);
    }
    std::vector<swarm::RobotId> ids;
    for (long long k = first; k <= final; ++k)
        ids.push_back(static_cast<swarm::RobotId>(k));
    return ids;
}

/// One robot of the process: its controller and chain node, and the DDS edge that runs it.
struct Robot {
    std::unique_ptr<swarm::robot::RobotNode> node;
    std::unique_ptr<swarm::node::NodeAdapter> adapter;
};

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-node", usage, [&]() -> int {
        const auto args = swarm::parse_command_line(
            argc, argv, {"--id", "--ids", "--run-dir", "--interface", "--peers", "--discovery-server"});
        const swarm::run::RunDir dir(args.required("--run-dir"));
        const auto config = swarm::run::join_run_config(args, dir);
        const auto ids = robots_of(args, config);
        const auto genesis = swarm::chain_files::read_genesis_file(dir.genesis().string());
        std::vector<swarm::chain::KeyPair> keys;
        for (const auto id : ids) {
            keys.push_back(swarm::chain_files::read_key_file(dir.key(id).string()));
            if (!genesis.sealer_index(keys.back().address()))
                throw std::runtime_error("robot " + std::to_string(id) + "'s key is not a sealer of the genesis");
        }
        const auto scope = swarm::run::run_scope(config, dir, args);
        std::filesystem::create_directories(dir.events());
        std::filesystem::create_directories(dir.chain());
        std::filesystem::create_directories(dir.up());

        swarm::dds::install_stop_handlers();
        // Declared before the robots, so that it outlives their endpoints: an adapter's readers
        // and writers are deleted through it (a participant gone first was a segfault at exit).
        std::unique_ptr<swarm::dds::Participant> participant;
        std::vector<Robot> robots;
        std::vector<swarm::node::NodeFiles> files;
        std::vector<std::optional<swarm::node::Restart>> restarts;
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const auto id = ids[i];
            robots.push_back({swarm::run::make_robot(config, genesis, id, std::move(keys[i])), {}});
            files.push_back({dir.event_log(id).string(), dir.stats(id).string(), dir.block_store(id).string(), scope.id,
                             dir.found_world(id).string()});
            restarts.emplace_back();
            // An empty log is a start that never got going (exit 4 at start-up), not a restart.
            std::error_code ec;
            if (std::filesystem::file_size(files.back().event_log, ec) > 0 && !ec)
                restarts.back() = restore(*robots.back().node, files.back(), genesis);
        }
        const bool restarted =
            std::any_of(restarts.begin(), restarts.end(), [](const auto& r) { return r.has_value(); });
        participant = swarm::node::container_participant(config, scope, ids.front(), ids.back(), restarted);
        for (std::size_t i = 0; i < ids.size(); ++i)
            robots[i].adapter = std::make_unique<swarm::node::NodeAdapter>(config, *participant, *robots[i].node,
                                                                           files[i], restarts[i]);

        // One thread per robot: each node waits, steps and publishes on its own, as its own
        // process would. The process exits with the first robot's (in id order) exit that is not
        // "finished", or the first error.
        std::vector<swarm::node::NodeExit> exits(ids.size(), swarm::node::NodeExit::finished);
        std::vector<std::exception_ptr> errors(ids.size());
        std::vector<std::thread> threads;
        for (std::size_t i = 0; i < ids.size(); ++i)
            threads.emplace_back([&, i] {
                try {
                    exits[i] = robots[i].adapter->run();
                } catch (...) {
                    errors[i] = std::current_exception();
                }
            });
        for (auto& t : threads)
            t.join();
        // Every file is closed by now (NodeAdapter::run): the process ends without DDS teardown.
        for (const auto& e : errors)
            if (e) {
                try {
                    std::rethrow_exception(e);
                } catch (const std::exception& error) {
                    std::fprintf(stderr, "swarm-node: %s\n", error.what());
                }
                swarm::dds::end_process(1);
            }
        for (const auto e : exits)
            if (e != swarm::node::NodeExit::finished)
                swarm::dds::end_process(static_cast<int>(e));
        swarm::dds::end_process(0);
    });
}
