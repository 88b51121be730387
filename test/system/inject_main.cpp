// swarm-inject: a hostile test participant. Joins a running swarm (it knows the run's id), waits for tick
// --at, then sends robot --target one chain message of each bad kind: malformed samples, a
// message from an unknown robot, one stamped at a tick when its sender was not linked, a block
// sealed by a key outside the genesis, a transaction with a forged signature. Exits 0 when sent.
#include "SwarmPubSubTypes.h"
#include "config/command_line.hpp"
#include "config/loader.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "node/chain/block_tree.hpp"
#include "node/chain/keys.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/dds/chain_convert.hpp"
#include "run/identity.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

int inject(int argc, char** argv)
{
    using namespace swarm;
    const auto args = parse_command_line(
        argc, argv, CommandLineSpec{.options = {"--run-dir", "--target", "--at", "--matched-file"}, .scenario = false});
    const run::RunDir dir(args.required("--run-dir"));
    Tick at = static_cast<Tick>(args.integer("--at", 0, 1'000'000'000, 50));
    if (std::filesystem::exists(dir.world_summary()))
        throw std::runtime_error("the run in " + dir.root().string() +
                                 " has ended (it has a world-summary.json): swarm-inject joins a running swarm");
    const auto config = load_config(dir.config().string());
    const int robots = config.swarm.robots;
    if (robots < 2)
        throw std::runtime_error("the run has " + std::to_string(robots) +
                                 " robot: a message from a linked robot needs 2");
    const int target = static_cast<int>(args.integer("--target", 0, robots - 1, 0));
    const auto genesis = chain_files::read_genesis_file(dir.genesis().string());
    const auto receiver = static_cast<RobotId>(target);
    const RobotId sender = receiver == 0 ? 1 : 0; // a real robot, linked to the target

    const swarm::dds::ParticipantIds ids(robots);
    swarm::dds::Participant participant(swarm::dds::ParticipantOptions{
        run::run_scope(config, dir), "swarm-inject", ids.injector(), ids.probed(), ids.with_a_tool()});
    std::atomic<Tick> now{0};
    swarm::dds::Reader<swarm_msgs::ClockTick, swarm_msgs::ClockTickPubSubType> ticks(
        participant, topics::tick, swarm::dds::TopicQos{}, [&](swarm_msgs::ClockTick&& t) { now = t.tick(); });
    // A robot's chain writer takes a sample as delivered after a while, unacknowledged; this one
    // ends its process after flush(), which must mean that every inbox has the samples.
    auto qos = swarm::dds::TopicQos::chain_from(sender);
    qos.positive_acks_for_s = 0;
    swarm::dds::Writer<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType> out(participant, topics::chain,
                                                                                         qos);
    // The test counts the nodes' rejections; a sample DDS refused would make it fail unexplained.
    auto send = [&](const swarm_msgs::ChainMessage& m) {
        if (!out.write(m))
            throw std::runtime_error("DDS refused a sample");
    };
    at = std::max<Tick>(at, 100);
    // Matching a new writer can take longer than a small lockstep swarm needs for the nodes'
    // link history (64 ticks): a message stamped before the match would arrive as "not linked".
    // Each wait gives up after clock.startup_timeout without progress, as a node does: a run
    // directory with no live swarm must not hold the injector forever.
    const double patience = config.clock.startup_timeout;
    const auto wait_for = [&](auto done, auto progress, const auto& what) {
        auto last = progress();
        auto since = std::chrono::steady_clock::now();
        while (!done()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            if (const auto p = progress(); p != last) {
                last = p;
                since = std::chrono::steady_clock::now();
            } else if (std::chrono::steady_clock::now() - since > std::chrono::duration<double>(patience)) {
                throw std::runtime_error("no live swarm for run " + dir.root().string() + ": " + what() + " after " +
                                         std::to_string(static_cast<int>(patience)) + " s (clock.startup_timeout)");
            }
        }
    };
    // Every node's inbox (the target's among them), and the world's clock.
    wait_for([&] { return out.matched() >= robots && ticks.matched() > 0; },
             [&] { return out.matched() + ticks.matched(); },
             [&] {
                 return std::to_string(out.matched()) + " of " + std::to_string(robots) + " nodes matched, clock " +
                        (ticks.matched() > 0 ? "matched" : "not matched");
             });
    // A run started with --start-when this file holds its first tick until then.
    if (const auto matched_file = args.option("--matched-file"); !matched_file.empty() && !std::ofstream(matched_file))
        throw std::runtime_error("cannot create " + matched_file);
    wait_for([&] { return now >= at; }, [&] { return Tick{now}; },
             [&] { return "no tick from the world since tick " + std::to_string(Tick{now}); });
    const Tick k = now;
    // Stamped with the sender's current tick, as a robot would.
    const auto stamp = [&] { return Tick{now}; };

    auto msg = [&](RobotId from, Tick tick, sync::Payload p) {
        static std::uint32_t seq = 1'000'000;
        return node::to_msg(sync::ChainMessage{from, receiver, tick, seq++, std::move(p)});
    };
    // Malformed on the wire.
    auto bad_kind = msg(sender, k, sync::Status{});
    bad_kind.kind(42);
    send(bad_kind);
    auto no_block = msg(sender, k, sync::NewBlock{});
    no_block.blocks().clear();
    send(no_block);
    // Well-formed but from nobody, or from a robot not linked when it was "sent".
    send(msg(static_cast<RobotId>(robots + 100), k, sync::Status{}));
    send(msg(sender, k - 100, sync::Status{})); // older than any node keeps links for
    // A block sealed by a key that is not a sealer of the genesis.
    const chain::BlockTree tree(genesis);
    const auto outsider = chain::derive_robot_key(987654321, 0).value();
    auto block = chain::build_block(genesis, tree.head().header, tree.head_hash(), tree.head_state(), {},
                                    genesis.period_ms, outsider);
    send(msg(sender, stamp(), sync::NewBlock{block}));
    // A transaction claiming to be from a sealer, signed by the outsider.
    chain::Transaction forged;
    forged.call = chain::ReportFire{chain::Location{0, 0}};
    chain::sign(forged, genesis.chain_id, outsider);
    forged.from = genesis.sealers.at(0).address;
    send(msg(sender, stamp(), sync::NewTransaction{forged}));
    out.flush(5.0);
    std::printf("swarm-inject: sent 6 bad messages to robot %u at tick %llu\n", receiver,
                static_cast<unsigned long long>(k));
    return 0;
}

constexpr const char* usage =
    "usage: swarm-inject --run-dir DIR [--target K] [--at TICK] [--matched-file M]\n"
    "  joins the running swarm of the run in DIR (of N >= 2 robots), waits for\n"
    "  tick TICK (in [0, 1000000000], default 50; at least 100) and sends robot K (in [0, N), default 0)\n"
    "  six bad chain messages. Without a live swarm (a finished run, or no node or tick for\n"
    "  clock.startup_timeout) it says so and exits 1. Exit: 0 sent, 1 error, 2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-inject", usage, [&] { return inject(argc, argv); });
}
