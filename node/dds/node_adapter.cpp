#include "node/dds/node_adapter.hpp"

#include "SwarmPubSubTypes.h"
#include "msgs/convert.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "node/dds/chain_convert.hpp"
#include "node/robot/event_log.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

namespace swarm::node {

using dds::Mailbox;

namespace {

/// What the listeners hand to the main loop.
struct Inbox {
    std::optional<swarm_msgs::Tick> tick;
    std::optional<swarm_msgs::Sensors> sensors;
    /// Chain messages by (sending tick, sender), in arrival order.
    std::map<std::pair<Tick, RobotId>, std::vector<sync::ChainMessage>> chain;
    std::map<std::string, std::uint64_t> wire_dropped; ///< by reason, not yet logged
    bool world_seen = false;
    bool world_lost = false;
};

/// A message of the chain QoS: reliable and transient-local with a deep history, because a
/// writer to a neighbour is created on first contact and its first samples may be written before
/// the neighbour's reader has matched it.
dds::TopicQos chain_qos(RobotId receiver) { return dds::TopicQos{256, 1, true, dds::robot_partition(receiver)}; }

} // namespace

struct NodeAdapter::Impl {
    using ChainWriter = dds::Writer<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType>;

    Impl(const ScenarioConfig& cfg, robot::RobotNode& r, const std::string& log_path)
        : config(cfg), robot(r), id(r.id()), log(std::fopen(log_path.c_str(), "w")),
          stats_path(log_path.substr(0, log_path.rfind('.')) + ".stats.json"),
          participant(dds::ParticipantOptions{cfg.dds.domain, "swarm-node-" + std::to_string(id),
                                              static_cast<int>(id) + 1, cfg.swarm.robots + 8}),
          tick_reader(participant, topics::tick, dds::TopicQos{},
                      [this](swarm_msgs::Tick&& t) { mailbox.post([&] { inbox.tick = std::move(t); }); },
                      [this](int matched) {
                          mailbox.post([&] {
                              if (matched > 0)
                                  inbox.world_seen = true;
                              else if (inbox.world_seen)
                                  inbox.world_lost = true;
                          });
                      }),
          // The world addresses each robot's readings to that robot's partition: no other
          // robot's sensors cross the wire to this process.
          sensors_reader(participant, topics::sensors, dds::TopicQos{1, 1, true, dds::robot_partition(id)},
                         [this](swarm_msgs::Sensors&& s) {
                             if (s.robot_id() == id)
                                 mailbox.post([&] { inbox.sensors = std::move(s); });
                         }),
          chain_reader(participant, topics::chain, chain_qos(id),
                       [this](swarm_msgs::ChainMessage&& m) {
                           auto converted = from_msg(m);
                           mailbox.post([&] {
                               if (!converted) {
                                   ++inbox.wire_dropped[std::string(to_string(converted.error()))];
                                   return;
                               }
                               auto msg = std::move(converted).value();
                               inbox.chain[{msg.tick, msg.sender}].push_back(std::move(msg));
                           });
                       }),
          actuation_writer(participant, topics::actuation, dds::TopicQos{})
    {
        if (log == nullptr)
            throw std::runtime_error("cannot create event log " + log_path);
    }
    ~Impl()
    {
        if (log != nullptr)
            std::fclose(log);
    }

    ChainWriter& writer_to(RobotId receiver)
    {
        auto& w = chain_writers[receiver];
        if (!w)
            w = std::make_unique<ChainWriter>(participant, topics::chain, chain_qos(receiver));
        return *w;
    }

    /// Lockstep: the senders of tick `k - 1` whose messages to us are not all here yet.
    std::vector<RobotId> barrier_missing(const swarm_msgs::Tick& t) const
    {
        std::vector<RobotId> missing;
        if (t.tick() == 0)
            return missing;
        for (const auto& c : t.chain_counts()) {
            if (c.receiver() != id)
                continue;
            const auto it = inbox.chain.find({t.tick() - 1, c.sender()});
            if ((it == inbox.chain.end() ? 0 : it->second.size()) < c.count())
                missing.push_back(c.sender());
        }
        return missing;
    }

    void write_line(const std::string& line)
    {
        if (line.empty())
            return;
        std::fputs(line.c_str(), log);
        std::fputc('\n', log);
    }

    ScenarioConfig config;
    robot::RobotNode& robot;
    RobotId id;
    std::FILE* log;
    std::string stats_path;
    Mailbox mailbox;
    Inbox inbox;
    dds::Participant participant;
    dds::Reader<swarm_msgs::Tick, swarm_msgs::TickPubSubType> tick_reader;
    dds::Reader<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType> sensors_reader;
    dds::Reader<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType> chain_reader;
    dds::Writer<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType> actuation_writer;
    std::map<RobotId, std::unique_ptr<ChainWriter>> chain_writers;
    swarm_msgs::ChainMessagePubSubType chain_type; ///< for the serialized size of what is sent
    std::uint64_t messages_out = 0;
    std::uint64_t bytes_out = 0; ///< CDR payload bytes of chain messages (for the benchmark)
};

NodeAdapter::NodeAdapter(const ScenarioConfig& config, robot::RobotNode& robot, const std::string& event_log)
    : m_impl(new Impl(config, robot, event_log))
{
}

NodeAdapter::~NodeAdapter() { delete m_impl; }

NodeExit NodeAdapter::run()
{
    auto& s = *m_impl;
    const auto& stop = dds::stop_requested();
    const bool lockstep = s.config.clock.mode == ClockMode::lockstep;

    // Announce readiness once the clock and the own sensors can reach us; the world starts
    // tick 0 only when every robot is ready.
    while (!stop && (s.tick_reader.matched() == 0 || s.sensors_reader.matched() == 0))
        s.mailbox.wait(0.05, [] { return false; });
    s.actuation_writer.write(dds::to_msg(s.id, -1, Actuation{}, {}));

    std::int64_t last_done = -1;
    Tick last_tick = 0;
    // A peer killed right after acknowledging a tick takes its unsent messages with it, and the
    // barrier would wait for them forever. A node gives up on them after half the dead-robot
    // timeout, so that it still answers in time and only the killed robot is declared dead. This
    // happens only when a process dies (a run is then not reproducible anyway) and is logged.
    const double barrier_timeout = s.config.clock.dead_robot_timeout / 2.0;
    std::optional<std::pair<Tick, dds::WallClock::time_point>> waiting_since;
    while (!stop) {
        std::vector<RobotId> gave_up_on;
        std::optional<swarm_msgs::Sensors> sensors;
        std::vector<sync::ChainMessage> delivered;
        std::map<std::string, std::uint64_t> wire_dropped;
        bool final_tick = false;
        bool lost = false;
        s.mailbox.wait(0.1, [&] {
            auto& in = s.inbox;
            lost = in.world_lost;
            final_tick = in.tick && in.tick->final_tick();
            if (lost || final_tick)
                return true;
            // A tick is ready when the clock has reached it and its readings are here (the two
            // topics arrive in either order), and, in lockstep, the barrier is met. In realtime
            // mode older ticks are simply skipped and chain messages used as they come.
            if (!in.tick || !in.sensors || static_cast<std::int64_t>(in.sensors->tick()) <= last_done ||
                in.tick->tick() < in.sensors->tick())
                return false;
            if (lockstep && in.tick->tick() != in.sensors->tick())
                return false;
            if (lockstep) {
                const auto missing = s.barrier_missing(*in.tick);
                if (!missing.empty()) {
                    if (!waiting_since || waiting_since->first != in.tick->tick())
                        waiting_since = {in.tick->tick(), dds::WallClock::now()};
                    if (dds::seconds_since(waiting_since->second) < barrier_timeout)
                        return false;
                    gave_up_on = missing;
                }
            }
            sensors = in.sensors;
            const Tick k = in.sensors->tick();
            // Hand everything sent before this tick to the robot: its delivery core (node/net)
            // decides what the network delivers now.
            for (auto it = in.chain.begin(); it != in.chain.end() && it->first.first < k;) {
                for (auto& m : it->second)
                    delivered.push_back(std::move(m));
                it = in.chain.erase(it);
            }
            wire_dropped.swap(in.wire_dropped);
            return true;
        });
        if (final_tick)
            break;
        if (lost) {
            std::fprintf(stderr, "swarm-node %u: lost the world; exiting\n", s.id);
            s.write_line(robot::final_line(last_tick, s.robot.chain()));
            return NodeExit::world_lost;
        }
        if (!sensors)
            continue;
        const auto readings = dds::from_msg(*sensors);
        if (!gave_up_on.empty()) {
            std::string ids;
            for (auto r : gave_up_on)
                ids += (ids.empty() ? "" : ",") + std::to_string(r);
            s.write_line("{\"tick\":" + std::to_string(readings.tick) + ",\"barrier_gave_up_on\":[" + ids + "]}");
        }
        auto step = s.robot.step(readings, std::move(delivered));
        last_done = static_cast<std::int64_t>(readings.tick);
        last_tick = readings.tick;

        std::map<RobotId, std::uint32_t> sent;
        for (const auto& m : step.outbox) {
            auto msg = to_msg(m);
            s.bytes_out += s.chain_type.getSerializedSizeProvider(&msg)();
            s.writer_to(m.receiver).write(msg);
            ++sent[m.receiver];
        }
        s.messages_out += step.outbox.size();
        s.actuation_writer.write(dds::to_msg(s.id, last_done, step.actuation, sent));
        s.write_line(step.event_line);
        for (const auto& [reason, count] : wire_dropped)
            s.write_line("{\"tick\":" + std::to_string(readings.tick) + ",\"wire_dropped\":{\"reason\":\"" + reason +
                         "\",\"count\":" + std::to_string(count) + "}}");
    }
    s.write_line(robot::final_line(last_tick, s.robot.chain()));
    // Traffic figures go beside the event log, not into it: swarm-sim has no wire to measure.
    if (auto* stats = std::fopen(s.stats_path.c_str(), "w")) {
        std::fprintf(stats, "{\"ticks\":%llu,\"chain_messages_out\":%llu,\"chain_bytes_out\":%llu}\n",
                     static_cast<unsigned long long>(last_tick + 1), static_cast<unsigned long long>(s.messages_out),
                     static_cast<unsigned long long>(s.bytes_out));
        std::fclose(stats);
    }
    return NodeExit::finished;
}

} // namespace swarm::node
