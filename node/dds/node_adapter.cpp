#include "node/dds/node_adapter.hpp"

#include "SwarmPubSubTypes.h"
#include "common/line_file.hpp"
#include "common/whole_file.hpp"
#include "msgs/chain_bundle.hpp"
#include "msgs/convert.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "node/chain/genesis.hpp"
#include "node/dds/adapter_lines.hpp"
#include "node/dds/chain_convert.hpp"
#include "node/dds/lockstep_barrier.hpp"
#include "node/drive/robot_driver.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace swarm::node {

using dds::Mailbox;

namespace {

/// What the listeners hand to the main loop.
struct Inbox {
    Inbox(RobotId self, double barrier_timeout) : chain(self, barrier_timeout) {}
    std::optional<TickAnnouncement> tick;
    std::optional<SensorReadings> sensors;
    LockstepBarrier chain; ///< the chain messages addressed to us, until their tick is stepped
    /// dds.chain: world: what the world relayed with `sensors`, sent to us in the tick before.
    std::vector<sync::ChainMessage> relayed;
    std::map<std::string, std::uint64_t> wire_dropped; ///< by reason, not yet logged
    bool world_seen = false;
    bool world_lost = false;
};

/// A tick the node may step, and what came in for it.
struct DueTick {
    SensorReadings readings;
    std::vector<sync::ChainMessage> arrived; ///< sent before this tick, for the delivery core
    std::vector<RobotId> gave_up_on;         ///< the barrier went on without their messages
    std::map<std::string, std::uint64_t> wire_dropped;
};

/// How a wait for the next tick ended.
struct Wake {
    bool final_tick = false;
    bool world_lost = false;
    std::optional<Tick> declared_dead; ///< a restarted node's robot is dead as of this tick
    std::optional<DueTick> due;        ///< nullopt: nothing to step yet (or a stop is due)
};

/// A stepped tick: what goes out on the wire.
struct TickReport {
    Tick tick = 0;
    robot::RobotStep step;
};

} // namespace

struct NodeAdapter::Impl {
    using ChainWriter = dds::Writer<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType>;

    Impl(const ScenarioConfig& cfg, dds::Participant& container, robot::RobotNode& r, NodeFiles node_files,
         std::optional<Restart> restarted, Clock& clock)
        : config(cfg), robot(r), id(r.id()), who("swarm-node " + std::to_string(id)),
          lockstep(cfg.clock.mode == ClockMode::lockstep), files(std::move(node_files)), restart(restarted),
          wall(clock), started(clock.now()),
          // A node gives up on a killed peer's unsent messages after half the dead-robot timeout,
          // so that it still answers in time and only the killed robot is declared dead.
          inbox(r.id(), cfg.clock.dead_robot_timeout / 2.0), participant(container),
          // Under dds.chain: world the sensors are the clock: a tick reader would cost every robot
          // a sample and two thread wake-ups a tick for nothing else (issue 25). A restarted node
          // keeps it, to read in the alive flags whether its robot was declared dead.
          clock_in_sensors(cfg.dds.chain_via_world && !restarted),
          // The world addresses each robot's readings to that robot's partition: no other
          // robot's sensors cross the wire to this process.
          sensors_reader(
              participant, topics::sensors, dds::TopicQos::robot_state(id),
              [this](swarm_msgs::Sensors&& s) {
                  if (s.robot_id() != id)
                      return;
                  std::optional<TickAnnouncement> announced;
                  if (clock_in_sensors) {
                      announced.emplace();
                      announced->tick = s.tick();
                      announced->final_tick = s.final_tick();
                  }
                  auto readings = dds::from_msg(s);
                  std::vector<sync::ChainMessage> relayed;
                  std::map<std::string, std::uint64_t> dropped;
                  const auto bundle = dds::unpack(s.inbox());
                  if (!bundle)
                      ++dropped["bad_bundle"];
                  for (const auto& m : bundle.value_or(std::vector<swarm_msgs::ChainMessage>{})) {
                      auto converted = from_msg(m);
                      if (!converted)
                          ++dropped[std::string(to_string(converted.error()))];
                      else
                          relayed.push_back(std::move(converted).value());
                  }
                  mailbox.post([&] {
                      if (announced)
                          inbox.tick = std::move(announced);
                      inbox.sensors = std::move(readings);
                      inbox.relayed = std::move(relayed);
                      for (const auto& [reason, count] : dropped)
                          inbox.wire_dropped[reason] += count;
                      return wakes_loop();
                  });
              },
              [this](int matched) {
                  if (clock_in_sensors)
                      world_matched(matched);
              }),
          via_world(cfg.dds.chain_via_world),
          actuation_writer(participant, topics::actuation, dds::TopicQos::robot_state(id))
    {
        if (!clock_in_sensors)
            tick_reader.emplace(
                participant, topics::tick, dds::TopicQos{},
                [this](swarm_msgs::ClockTick&& t) {
                    auto announced = from_msg(t);
                    mailbox.post([&] {
                        inbox.tick = std::move(announced);
                        return wakes_loop();
                    });
                },
                [this](int matched) { world_matched(matched); });
        if (!via_world) {
            // One reader and one writer for the whole run, whoever the neighbours are: the
            // reader's filter has the writers send it what is addressed to this robot alone.
            chain_reader.emplace(participant,
                                 participant.addressed_to<swarm_msgs::ChainMessagePubSubType>(topics::chain, id),
                                 dds::TopicQos::chain_inbox(), [this](swarm_msgs::ChainMessage&& m) {
                                     auto converted = from_msg(m);
                                     mailbox.post([&] {
                                         if (!converted)
                                             ++inbox.wire_dropped[std::string(to_string(converted.error()))];
                                         else
                                             inbox.chain.arrived(std::move(converted).value());
                                         return wakes_loop();
                                     });
                                 });
            chain_writer.emplace(participant, topics::chain, dds::TopicQos::chain_from(id));
        }
        if (!restart)
            open_files();
    }

    /// A new node's files are created (or replaced); a restarted node's are opened to go on after
    /// what they hold: the log's whole lines, the store's whole records (a torn tail is cut).
    void open_files()
    {
        RobotFiles robot_files{files.event_log,
                               files.block_store,
                               {chain::genesis_hash(robot.chain().tree().genesis()), files.run_id},
                               std::nullopt};
        if (restart)
            robot_files.restart_store_bytes = restart->store_bytes;
        driver.emplace(robot, robot_files);
        if (driver->log().torn_bytes() != 0)
            std::fprintf(stderr, "%s: cut a torn last line (%zu bytes, no newline) off %s\n", who.c_str(),
                         driver->log().torn_bytes(), driver->log().name().c_str());
    }

    /// The clock's reader matched or lost the world.
    void world_matched(int matched)
    {
        mailbox.post([&] {
            if (matched > 0)
                inbox.world_seen = true;
            else if (inbox.world_seen)
                inbox.world_lost = true;
        });
    }

    /// Whether the reader the clock comes in has matched the world.
    bool clock_matched() const { return tick_reader ? tick_reader->matched() > 0 : sensors_reader.matched() > 0; }

    /// A restarted node's first tick: the world still counts its robot alive, so it rejoins.
    void rejoin(Tick tick)
    {
        open_files();
        joined_at = tick;
        const auto& tree = robot.chain().tree();
        rejoin_line = restart_line(tick, restart->reloaded_blocks, tree.head_hash(), tree.height());
        std::fprintf(stderr, "%s: rejoined at tick %llu with %zu blocks from its store (height %llu)\n", who.c_str(),
                     static_cast<unsigned long long>(tick), restart->reloaded_blocks,
                     static_cast<unsigned long long>(tree.height()));
    }

    /// The world declared the robot dead before its restarted node came up: nothing to rejoin.
    NodeExit refuse(Tick tick)
    {
        std::fprintf(stderr,
                     "%s: the world has declared robot %u dead (tick %llu's alive flags); a restarted node cannot "
                     "rejoin, exiting with its event log and block store untouched\n",
                     who.c_str(), id, static_cast<unsigned long long>(tick));
        return NodeExit::declared_dead;
    }

    /// Says, by creating files.found_world, that the world's clock and this robot's sensors have
    /// matched. A launcher waits on the file, so a write that fails ends the whole process at once
    /// (in a packed one, the other robots' threads would keep it alive until the start-up
    /// timeout).
    void say_found_world() const
    {
        try {
            write_whole_file(files.found_world, "", "found-world marker");
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s\n", who.c_str(), e.what());
            dds::end_process(1);
        }
    }

    /// Announces readiness once the clock, the own sensors and every robot's chain endpoints
    /// have matched; the world starts tick 0 only when every robot is ready. False when the
    /// clock or the sensors did not within clock.startup_timeout (wall s).
    bool announce_ready()
    {
        const auto& stop = dds::stop_requested();
        const auto since = wall.now();
        // Each start-up stage is said as it is reached, so that a start stuck at scale says where.
        bool clock = false, sensors = false, chain = false, said_found = files.found_world.empty();
        const auto stage = [&](bool& reached, bool now, const char* what) {
            if (reached || !now)
                return;
            reached = true;
            std::fprintf(stderr, "%s: start-up: %s after %.2f s\n", who.c_str(), what, wall.seconds_since(since));
        };
        // Every robot's chain writer and inbox (this one's own among them) match before tick 0,
        // so that the first ticks do not share the cores with discovery. A restarted node joins
        // a swarm in which some may be dead; its inbox's history covers a late match.
        const int robots = config.swarm.robots;
        double next_progress = 30.0; // a start that takes long says how far it got
        const auto chain_matched = [&] {
            return restart || via_world || (chain_writer->matched() >= robots && chain_reader->matched() >= robots);
        };
        const auto chain_counts = [&]() -> std::string {
            if (via_world) // no chain endpoints exist to count
                return "none: dds.chain: world relays";
            return "writer matched " + std::to_string(chain_writer->matched()) + " of " + std::to_string(robots) +
                   " inboxes, inbox " + std::to_string(chain_reader->matched()) + " of " + std::to_string(robots) +
                   " writers";
        };
        while (!stop && !(clock && sensors && chain)) {
            stage(clock, clock_matched(),
                  clock_in_sensors ? "matched the world's clock, which its sensors carry (dds.chain: world)"
                                   : "matched the world's clock");
            stage(sensors, sensors_reader.matched() > 0, "matched its sensors");
            if (clock && sensors && !said_found) {
                say_found_world();
                said_found = true;
            }
            stage(chain, chain_matched(),
                  via_world ? "no chain endpoints to match (dds.chain: world relays)"
                            : "matched every robot's chain endpoints");
            if (clock && sensors && !chain && wall.seconds_since(since) >= config.clock.startup_timeout / 2) {
                // Seen once in 168 robots packed 42 a process: one inbox short for minutes. The
                // run goes on; a late match still brings the writer's history.
                std::fprintf(stderr,
                             "%s: start-up: gave up waiting for every robot's chain endpoints after %.0f s (half of "
                             "clock.startup_timeout): %s\n",
                             who.c_str(), wall.seconds_since(since), chain_counts().c_str());
                chain = true;
            }
            if (clock && sensors && chain)
                break;
            if (wall.seconds_since(since) >= next_progress) {
                next_progress += 30.0;
                std::fprintf(stderr, "%s: start-up: after %.0f s, clock %s, sensors %s, chain endpoints %s\n",
                             who.c_str(), wall.seconds_since(since), clock ? "matched" : "unmatched",
                             sensors ? "matched" : "unmatched", chain_counts().c_str());
            }
            if (wall.seconds_since(since) >= config.clock.startup_timeout) {
                std::fprintf(stderr,
                             "swarm-node %u: %s on domain %d after %g s (clock.startup_timeout): clock %s, "
                             "sensors %s, chain endpoints %s (%s)%s\n",
                             id, clock ? "not ready" : "no world", participant.domain(), config.clock.startup_timeout,
                             clock ? "matched" : "unmatched", sensors ? "matched" : "unmatched",
                             chain ? "matched" : "unmatched", chain_counts().c_str(), server_unheard(clock).c_str());
                return false;
            }
            mailbox.wait(0.05, [] { return false; });
        }
        actuations_out += actuation_writer.send(dds::to_msg(id, -1, Actuation{}, {}), who, 0);
        std::fprintf(stderr, "%s: start-up: announced ready after %.2f s\n", who.c_str(), wall.seconds_since(since));
        return true;
    }

    /// Under the mailbox lock: whether what came in lets wait_for_tick() return now. Pure, for the
    /// listeners to ask before they wake the loop; only the barrier's give-up is left to the
    /// loop's own bounded wait.
    bool wakes_loop() const
    {
        const auto& in = inbox;
        if (!in.tick)
            return false;
        if (in.tick->final_tick || (restart && !driver))
            return true;
        return readings_due() && (!lockstep || via_world || in.chain.missing(*in.tick).empty());
    }

    /// For a start that timed out under dds.discovery: server: the world is the server, so a node
    /// that never matched the clock never heard from it.
    std::string server_unheard(bool clock_matched) const
    {
        if (participant.discovery().empty() || clock_matched)
            return "";
        return "; the discovery server never answered (this node is its " + participant.discovery() + ")";
    }

    /// Waits (a bounded while, so that the caller sees a stop) for the next tick to step, and
    /// takes what came in for it. Only transport completeness is judged here: which messages
    /// the network delivers now is the robot's delivery core's business.
    Wake wait_for_tick()
    {
        Wake wake;
        mailbox.wait(0.1, [&] {
            auto& in = inbox;
            if (restart && !driver && in.tick && (id >= in.tick->alive.size() || !in.tick->alive[id])) {
                wake.declared_dead = in.tick->tick;
                return true;
            }
            wake.world_lost = in.world_lost;
            wake.final_tick = in.tick && in.tick->final_tick;
            if (wake.world_lost || wake.final_tick)
                return true;
            if (!readings_due())
                return false;
            const Tick k = in.sensors->tick;
            if (via_world) { // complete by construction: the world relayed the tick before's
                wake.due = DueTick{*in.sensors, std::exchange(in.relayed, {}), {}, std::exchange(in.wire_dropped, {})};
                return true;
            }
            std::vector<RobotId> gave_up_on;
            if (lockstep) {
                auto verdict = in.chain.check(*in.tick, wall.seconds_since(started));
                if (!verdict.ready)
                    return false;
                gave_up_on = std::move(verdict.gave_up_on);
            }
            wake.due = DueTick{*in.sensors, in.chain.take_sent_before(k), std::move(gave_up_on),
                               std::exchange(in.wire_dropped, {})};
            return true;
        });
        return wake;
    }

    /// Under the mailbox lock: the clock has reached a tick not stepped yet and its readings are
    /// here (the two topics arrive in either order). In realtime mode older ticks are simply
    /// skipped and chain messages used as they come; lockstep steps exactly the clock's tick.
    bool readings_due() const
    {
        const auto& in = inbox;
        if (!in.tick || !in.sensors || static_cast<std::int64_t>(in.sensors->tick) <= last_done ||
            in.tick->tick < in.sensors->tick)
            return false;
        return !lockstep || in.tick->tick == in.sensors->tick;
    }

    /// Runs the robot for one tick through its driver, which logs it and stores the blocks
    /// accepted in it (write-ahead: a sealer restarted after a crash knows every block it sent).
    TickReport step(DueTick due)
    {
        std::vector<std::string> before, after;
        if (!rejoin_line.empty())
            before.push_back(std::exchange(rejoin_line, {}));
        if (!due.gave_up_on.empty())
            before.push_back(barrier_gave_up_line(due.readings.tick, due.gave_up_on));
        for (const auto& [reason, count] : due.wire_dropped)
            after.push_back(wire_dropped_line(due.readings.tick, reason, count));
        TickReport report{due.readings.tick, driver->tick(due.readings, std::move(due.arrived), before, after)};
        if (last_done < 0)
            cpu_until_first_tick = dds::process_cpu_seconds();
        last_done = static_cast<std::int64_t>(report.tick);
        last_tick = report.tick;
        return report;
    }

    /// Sends the tick's chain messages and the actuation that acknowledges it.
    void publish(const TickReport& report)
    {
        std::map<RobotId, std::uint32_t> sent;
        std::vector<swarm_msgs::ChainMessage> outbox;
        for (const auto& m : report.step.outbox) {
            auto msg = to_msg(m);
            bytes_out += chain_type.getSerializedSizeProvider(&msg)();
            if (via_world)
                outbox.push_back(std::move(msg));
            else
                chain_writer->send(msg, who, report.tick);
            ++sent[m.receiver];
        }
        messages_out += report.step.outbox.size();
        auto actuation = dds::to_msg(id, last_done, report.step.actuation, sent);
        actuation.outbox(dds::pack(outbox));                   // dds.chain: world: the world relays them
        actuation.rejoin(restart && report.tick == joined_at); // the world records the restart
        actuations_out += actuation_writer.send(actuation, who, report.tick);
    }

    /// The world went away before the final tick.
    NodeExit lose_world()
    {
        std::fprintf(stderr, "swarm-node %u: lost the world; exiting\n", id);
        if (!driver)
            return NodeExit::world_lost; // a restarted node that never rejoined leaves its files as they were
        driver->finish(last_tick);
        return NodeExit::world_lost;
    }

    /// The run is over: the final line, and the traffic figures beside the event log, not in it
    /// (swarm-sim has no wire to measure, and its log must be the same bytes).
    void finish()
    {
        if (!driver) {
            std::fprintf(stderr, "%s: the run ended before the restarted node rejoined\n", who.c_str());
            return;
        }
        driver->finish(last_tick); // throws FileError when the log or the store did not reach the disk
        LineFile stats(files.stats, "traffic figures");
        TrafficStats figures;
        figures.ticks = last_tick + 1;
        figures.actuations_out = actuations_out;
        figures.chain_messages_out = messages_out;
        figures.chain_bytes_out = bytes_out;
        if (restart)
            figures.restart = TrafficStats::Restart{joined_at, restart->reloaded_blocks};
        figures.process_cpu_until_first_tick_s = cpu_until_first_tick;
        figures.process_cpu_s = dds::process_cpu_seconds();
        stats.line(stats_json(figures));
        stats.close();
    }

    ScenarioConfig config;
    robot::RobotNode& robot;
    RobotId id;
    std::string who; ///< "swarm-node K", for stderr
    bool lockstep;
    NodeFiles files;
    std::optional<Restart> restart;
    std::optional<RobotDriver> driver; ///< with the files: from the start, or once a restarted node rejoins
    std::string rejoin_line;           ///< a restarted node's first line, logged with its first tick
    Tick joined_at = 0;                ///< a restarted node's first tick
    double cpu_until_first_tick = 0;   ///< the process's CPU s when this robot stepped its first
    Clock& wall;                       ///< times the start-up and the barrier's give-up
    Clock::time_point started;         ///< the barrier's
    std::int64_t last_done = -1;       ///< the last tick stepped; -1 before tick 0
    Tick last_tick = 0;
    Mailbox mailbox;
    Inbox inbox;
    dds::Participant& participant; ///< the process's, shared by the robots it holds
    bool clock_in_sensors;         ///< no swarm/tick reader: the sensors carry the tick (dds.chain: world)
    dds::Reader<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType> sensors_reader;
    std::optional<dds::Reader<swarm_msgs::ClockTick, swarm_msgs::ClockTickPubSubType>> tick_reader;
    bool via_world; ///< dds.chain: world: no swarm/chain endpoints; the world relays (config/scenario.hpp)
    std::optional<dds::Reader<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType>> chain_reader;
    std::optional<ChainWriter> chain_writer;
    dds::Writer<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType> actuation_writer;
    swarm_msgs::ChainMessagePubSubType chain_type; ///< for the serialized size of what is sent
    std::uint64_t messages_out = 0;
    std::uint64_t actuations_out = 0; ///< what an observer can count against (test/bench/record_bench.sh)
    std::uint64_t bytes_out = 0;      ///< CDR payload bytes of chain messages (for the benchmark)
};

NodeAdapter::NodeAdapter(const ScenarioConfig& config, dds::Participant& participant, robot::RobotNode& robot,
                         NodeFiles files, std::optional<Restart> restart, Clock& clock)
    : m_impl(std::make_unique<Impl>(config, participant, robot, std::move(files), restart, clock))
{
}

NodeAdapter::~NodeAdapter() = default;

std::unique_ptr<dds::Participant> container_participant(const ScenarioConfig& config, const dds::RunScope& run,
                                                        RobotId first, RobotId last, bool restarted)
{
    std::string name = "swarm-node-" + std::to_string(first);
    if (last != first)
        name += "-" + std::to_string(last);
    // A restarted node takes an id its killed process did not hold. Fast DDS 2.9's shared-memory
    // transport names a participant's ports after its id, and a participant that takes over the
    // ports of a killed one recreates them while its peers may go on writing into the old ones
    // (eProsima/Fast-DDS#4728, fixed after 2.9): on its old id, a restarted node got no sample
    // from the world in 5 of 32 starts (docs/decisions.md).
    const dds::ParticipantIds ids(config.swarm.robots);
    const int participant_id = restarted ? ids.restarted_node(first) : ids.node(first);
    dds::ParticipantOptions options{run, name, participant_id, ids.probed(), ids.run_participants()};
    options.hosted_robots = static_cast<int>(last - first) + 1;
    // A participant presents one certificate, and the permissions of one robot: under DDS
    // Security a process holds one robot, or its permissions would let it write for several.
    if (!run.security_dir.empty() && last != first)
        throw dds::DdsError(name + ": dds.security is on: one robot per swarm-node process (--id), not --ids " +
                            std::to_string(first) + "-" + std::to_string(last));
    options.identity = dds::robot_identity(first);
    auto participant = std::make_unique<dds::Participant>(options);
    std::fprintf(stderr, "%s: start-up: participant %d on domain %d, run %s\n", name.c_str(), participant_id,
                 run.domain, run.id.c_str());
    return participant;
}

NodeExit NodeAdapter::run()
{
    auto& s = *m_impl;
    const auto& stop = dds::stop_requested();
    if (!s.announce_ready())
        return NodeExit::no_world;
    while (!stop) {
        auto wake = s.wait_for_tick();
        if (wake.declared_dead)
            return s.refuse(*wake.declared_dead);
        if (wake.final_tick)
            break;
        if (wake.world_lost)
            return s.lose_world();
        if (!wake.due)
            continue;
        if (!s.driver)
            s.rejoin(wake.due->readings.tick);
        s.publish(s.step(std::move(*wake.due)));
    }
    s.finish();
    return NodeExit::finished;
}

} // namespace swarm::node
