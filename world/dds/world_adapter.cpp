#include "world/dds/world_adapter.hpp"

#include "SwarmPubSubTypes.h"
#include "msgs/chain_bundle.hpp"
#include "msgs/convert.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "world/dds/world_msgs.hpp"
#include "world/drive/world_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>

namespace swarm::world {

using dds::Mailbox;

namespace {

/// The newest actuation of one robot, as the listener saw it.
struct Latest {
    std::int64_t tick = -2; ///< -2: nothing yet; -1: ready
    swarm_msgs::Actuation msg;
    Clock::time_point received{};
    bool restarted = false; ///< a restarted node's first acknowledgement came, not yet noted
};

dds::ParticipantOptions options(const ScenarioConfig& config, const dds::RunScope& run)
{
    const dds::ParticipantIds ids(config.swarm.robots);
    dds::ParticipantOptions o{run, "swarm-world", ids.world(), ids.probed(), ids.run_participants()};
    o.hosted_robots = config.swarm.robots; // the world reads and writes every robot's state
    o.identity = dds::world_identity;
    o.discovery = dds::ParticipantOptions::Discovery::server;
    return o;
}

} // namespace

/// The DDS transport of the world's ticks (WorldDriver owns their order).
struct WorldAdapter::Impl final : WorldTransport {
    Impl(const ScenarioConfig& cfg, const dds::RunScope& run, World& w, TraceWriter& t, FireLog& f, Clock& c)
        : config(cfg), world(w), trace(t), fire_log(f), clock(c), latest(static_cast<std::size_t>(cfg.swarm.robots)),
          participant(options(cfg, run)), tick_writer(participant, topics::tick, dds::TopicQos{}),
          links_writer(participant, topics::links, dds::TopicQos{}),
          world_writer(participant, topics::world, dds::TopicQos{})
    {
        // One sensors writer and one actuation reader per robot, each in that robot's partition:
        // a reading reaches its robot only, and a command is read only from the partition that
        // DDS Security lets robot K alone write (docs/security.md).
        for (RobotId id = 0; id < latest.size(); ++id) {
            sensors_writers.push_back(
                std::make_unique<SensorsWriter>(participant, topics::sensors, dds::TopicQos::robot_state(id)));
            actuation_readers.push_back(
                std::make_unique<ActuationReader>(participant, topics::actuation, dds::TopicQos::robot_state(id),
                                                  [this, id](swarm_msgs::Actuation&& a) { take(id, std::move(a)); }));
        }
    }

    /// Robot `id`'s command, read from its partition: one that names another robot is refused.
    void take(RobotId id, swarm_msgs::Actuation&& a)
    {
        mailbox.post([&] {
            if (a.robot_id() != id) {
                ++foreign_actuations;
                return false;
            }
            auto& slot = latest[id];
            if (a.tick() < slot.tick)
                return false; // late duplicate
            // Latched: later acknowledgements replace the message. No later one can replace
            // it in the reader's history before it is read (depth 1): the node sends its
            // next only after the next tick, which waits for this one.
            if (a.rejoin())
                slot.restarted = true;
            const bool answers = slot.tick < awaited && a.tick() >= awaited;
            slot.tick = a.tick();
            slot.msg = std::move(a);
            slot.received = clock.now();
            // The loop waits for every robot's answer: the last one wakes it, not each one. (A
            // robot declared dead may still answer: then the loop wakes early and waits again.)
            return answers && unanswered > 0 && --unanswered == 0;
        });
    }

    /// Under the mailbox lock: from now on the loop waits until every robot alive has answered
    /// `tick` (-1: is ready).
    void expect_answers(std::int64_t tick)
    {
        awaited = tick;
        unanswered = 0;
        for (RobotId id = 0; id < latest.size(); ++id)
            if (world.alive(id) && latest[id].tick < tick)
                ++unanswered;
    }

    void publish(const World&, const std::vector<Behaviour>& behaviour) override { send(behaviour, false); }
    Answers await_answers(World&, RunSummary& summary) override;
    Answers newest_answers(World&, RunSummary& summary) override;
    bool stopping() const override { return dds::stop_requested(); }

    void send(const std::vector<Behaviour>& behaviour, bool final_tick);
    void wait_for_nodes();
    void wait_for_gate(const std::filesystem::path& gate);
    void declare_dead(RobotId id, Tick k, RunSummary& summary);
    void note_restarts(Tick k, RunSummary& summary);
    /// The lockstep barrier of tick k+1: what every robot that answered tick k sent in it.
    void count_chain_messages(Tick k, RunSummary& summary);

    ScenarioConfig config;
    World& world;
    TraceWriter& trace;
    FireLog& fire_log;
    Clock& clock;
    Mailbox mailbox;
    std::vector<Latest> latest; ///< guarded by mailbox
    std::int64_t awaited = -1;  ///< the tick whose answers the loop waits for; guarded by mailbox
    std::size_t unanswered = 0; ///< robots alive that have not answered it; guarded by mailbox
    dds::Participant participant;
    dds::Writer<swarm_msgs::ClockTick, swarm_msgs::ClockTickPubSubType> tick_writer;
    using SensorsWriter = dds::Writer<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType>;
    std::vector<std::unique_ptr<SensorsWriter>> sensors_writers; ///< by robot id
    dds::Writer<swarm_msgs::Links, swarm_msgs::LinksPubSubType> links_writer;
    dds::Writer<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType> world_writer;
    using ActuationReader = dds::Reader<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType>;
    std::vector<std::unique_ptr<ActuationReader>> actuation_readers; ///< by robot id
    std::uint64_t foreign_actuations = 0; ///< commands in one robot's partition naming another; guarded by mailbox
    std::vector<swarm_msgs::ChainCount> chain_counts; ///< sent in the previous tick, for the barrier
    /// dds.chain: world: per receiver, the chain messages sent to it in the previous tick, which go
    /// out with its next sensors.
    std::vector<std::vector<swarm_msgs::ChainMessage>> relayed =
        std::vector<std::vector<swarm_msgs::ChainMessage>>(static_cast<std::size_t>(config.swarm.robots));
};

WorldAdapter::WorldAdapter(const ScenarioConfig& config, const dds::RunScope& run, World& world, TraceWriter& trace,
                           FireLog& fire_log, Clock& clock)
    : m_impl(std::make_unique<Impl>(config, run, world, trace, fire_log, clock))
{
}

// Here, where Impl is complete.
WorldAdapter::~WorldAdapter() = default;

void WorldAdapter::Impl::send(const std::vector<Behaviour>& behaviour, bool final_tick)
{
    const auto n = static_cast<RobotId>(world.robot_count());
    const bool relay = config.dds.chain_via_world;
    // Sensors before the tick: a node that sees tick k is about to see its readings of tick k.
    // Under dds.chain: world a node steps on its sensors alone, so they also say the run is over.
    if (!final_tick || relay) {
        for (RobotId id = 0; id < n; ++id) {
            if (!world.alive(id))
                continue;
            auto sensors = dds::to_msg(id, world.sense(id));
            if (relay) {
                sensors.inbox(dds::pack(relayed[id])); // what was sent to it in the tick before
                sensors.final_tick(final_tick);
            }
            sensors_writers[id]->send(sensors, "swarm-world", world.tick());
        }
        for (auto& inbox : relayed)
            inbox.clear(); // a dead robot's too: nobody delivers to it
    }
    if (!final_tick)
        links_writer.send(links_msg(world.tick(), world.links()), "swarm-world", world.tick());
    world_writer.send(world_state_msg(world, behaviour), "swarm-world", world.tick());
    tick_writer.send(tick_msg(world, chain_counts, final_tick), "swarm-world", world.tick());
}

void WorldAdapter::Impl::wait_for_nodes()
{
    const auto start = clock.now();
    {
        std::lock_guard lock(mailbox.mutex());
        expect_answers(-1);
    }
    const bool all_ready = mailbox.wait(config.clock.startup_timeout, [&] {
        for (const auto& l : latest)
            if (l.tick < -1)
                return false;
        return true;
    });
    if (all_ready || dds::stop_requested())
        return;
    std::string missing;
    std::lock_guard lock(mailbox.mutex());
    for (std::size_t id = 0; id < latest.size(); ++id)
        if (latest[id].tick < -1)
            missing += (missing.empty() ? "" : ", ") + std::to_string(id);
    throw StartupError("robots " + missing + " did not come up within " + std::to_string(clock.seconds_since(start)) +
                       " s (clock.startup_timeout)");
}

void WorldAdapter::Impl::wait_for_gate(const std::filesystem::path& gate)
{
    // A file, not DDS: what opens the gate (a monitor) may write no topic of the run.
    std::fprintf(stderr, "swarm-world: every node is up; the first tick waits for %s\n", gate.c_str());
    const auto start = clock.now();
    const auto in_time = [&](const std::string& what) {
        if (clock.seconds_since(start) > config.clock.startup_timeout)
            throw StartupError(what + " within " + std::to_string(clock.seconds_since(start)) +
                               " s (clock.startup_timeout)");
    };
    while (!std::filesystem::exists(gate)) {
        if (dds::stop_requested())
            return;
        in_time(gate.string() + " did not appear");
        clock.sleep_until(clock.now() + std::chrono::milliseconds(20));
    }
    // The gate names the topics its opener reads. Its readers have matched the world's writers;
    // the writers must match them too before tick 0, or a volatile reader misses what is written
    // in between (seen: a recording whose first tick was 1).
    std::set<std::string> topics;
    std::ifstream lines(gate);
    for (std::string topic; std::getline(lines, topic);)
        topics.insert(topic);
    const int robots = config.swarm.robots;
    const auto matched_the_opener = [&] {
        const int node_clocks = config.dds.chain_via_world ? 0 : robots;           // see send()
        if (topics.contains(topics::tick) && tick_writer.matched() <= node_clocks) // past every node's reader
            return false;
        if (topics.contains(topics::sensors))
            for (const auto& w : sensors_writers)
                if (w->matched() <= 1) // past its robot's reader
                    return false;
        return (!topics.contains(topics::links) || links_writer.matched() >= 1) &&
               (!topics.contains(topics::world) || world_writer.matched() >= 1);
    };
    while (!matched_the_opener()) {
        if (dds::stop_requested())
            return;
        in_time("the world's writers did not match the readers of " + gate.string() + "'s topics");
        clock.sleep_until(clock.now() + std::chrono::milliseconds(20));
    }
}

void WorldAdapter::Impl::declare_dead(RobotId id, Tick k, RunSummary& summary)
{
    world.set_alive(id, false);
    summary.dead.push_back(id);
    summary.died_at.push_back(k);
    std::fprintf(stderr, "swarm-world: robot %u declared dead at tick %llu (no acknowledgement for %.1f s)\n", id,
                 static_cast<unsigned long long>(k), config.clock.dead_robot_timeout);
}

void WorldAdapter::Impl::note_restarts(Tick k, RunSummary& summary)
{
    // Under the mailbox lock. A robot not yet declared dead takes its restarted node back: it
    // acknowledges the tick it finds, as its old process would have. A dead one stays dead (the
    // node reads that in the tick's alive flags and refuses to run).
    for (RobotId id = 0; id < latest.size(); ++id) {
        if (!latest[id].restarted)
            continue;
        latest[id].restarted = false;
        if (!world.alive(id)) {
            std::fprintf(stderr, "swarm-world: robot %u restarted after it was declared dead; it stays dead\n", id);
            continue;
        }
        summary.restarts.push_back({id, k});
        std::fprintf(stderr, "swarm-world: robot %u restarted at tick %llu\n", id, static_cast<unsigned long long>(k));
    }
}

Answers WorldAdapter::Impl::await_answers(World&, RunSummary& summary)
{
    const Tick k = world.tick();
    const auto want = static_cast<std::int64_t>(k);
    const auto n = world.robot_count();
    auto all_acked = [&] {
        for (RobotId id = 0; id < n; ++id)
            if (world.alive(id) && latest[id].tick < want)
                return false;
        return true;
    };
    const auto start = clock.now();
    {
        std::lock_guard lock(mailbox.mutex());
        expect_answers(want);
    }
    while (!mailbox.wait(0.05, all_acked)) {
        if (dds::stop_requested())
            break;
        if (clock.seconds_since(start) < config.clock.dead_robot_timeout)
            continue;
        std::lock_guard lock(mailbox.mutex());
        for (RobotId id = 0; id < n; ++id)
            if (world.alive(id) && latest[id].tick < want)
                declare_dead(id, k, summary);
    }

    Answers out(n);
    {
        std::lock_guard lock(mailbox.mutex());
        for (RobotId id = 0; id < n; ++id) {
            if (!world.alive(id) || latest[id].tick != want)
                continue;
            ++summary.acknowledged[id];
            out[id] = dds::from_msg(latest[id].msg);
            if (!out[id])
                ++summary.invalid_actuations;
        }
    }
    count_chain_messages(k, summary);
    return out;
}

Answers WorldAdapter::Impl::newest_answers(World&, RunSummary& summary)
{
    const Tick k = world.tick();
    const auto n = world.robot_count();
    Answers out(n);
    {
        std::lock_guard lock(mailbox.mutex());
        const auto now = clock.now();
        for (RobotId id = 0; id < n; ++id) {
            if (!world.alive(id))
                continue;
            const auto& l = latest[id];
            if (std::chrono::duration<double>(now - l.received).count() > config.clock.dead_robot_timeout) {
                declare_dead(id, k, summary);
                continue;
            }
            if (l.tick == static_cast<std::int64_t>(k))
                ++summary.acknowledged[id];
            // Realtime: the newest command holds until the node sends another, as on a real robot.
            out[id] = dds::from_msg(l.msg);
            if (!out[id])
                ++summary.invalid_actuations;
        }
    }
    count_chain_messages(k, summary);
    return out;
}

void WorldAdapter::Impl::count_chain_messages(Tick k, RunSummary& summary)
{
    const auto n = world.robot_count();
    std::lock_guard lock(mailbox.mutex());
    note_restarts(k, summary);
    chain_counts.clear();
    for (RobotId id = 0; id < n; ++id) {
        if (!world.alive(id) || latest[id].tick != static_cast<std::int64_t>(k))
            continue;
        if (!config.dds.chain_via_world) {
            for (const auto& c : latest[id].msg.chain_sent())
                if (c.sender() == id && c.receiver() < n)
                    chain_counts.push_back(c);
            continue;
        }
        // Passed on as they were sent, as swarm/chain carries them: the receiver's node judges
        // each (its peer layer refuses a misaddressed one or one from a robot not linked to it).
        auto outbox = dds::unpack(latest[id].msg.outbox());
        if (!outbox) {
            ++summary.invalid_actuations; // not a bundle: none of it is relayed
            continue;
        }
        for (auto& m : *outbox)
            if (m.receiver() < n)
                relayed[m.receiver()].push_back(std::move(m));
    }
}

RunSummary WorldAdapter::run(const std::filesystem::path& start_gate)
{
    auto& s = *m_impl;
    s.wait_for_nodes();
    if (!start_gate.empty() && !dds::stop_requested())
        s.wait_for_gate(start_gate);

    WorldDriver driver(s.config, s.config.clock.mode, s.world, s.trace, s.fire_log, s.clock);
    RunSummary summary = driver.run(s);
    {
        std::lock_guard lock(s.mailbox.mutex());
        summary.invalid_actuations += s.foreign_actuations;
    }
    s.send(driver.behaviour(), true);
    // Reliable delivery of the final tick (nodes exit on it) and the final state (monitors print
    // it) before the participant goes away.
    s.tick_writer.flush(2.0);
    s.world_writer.flush(2.0);
    if (s.config.dds.chain_via_world) { // the nodes' final tick: 2 s for all, as a killed node never answers
        const auto until = s.clock.now() + std::chrono::seconds(2);
        for (auto& w : s.sensors_writers)
            w->flush(std::max(0.0, std::chrono::duration<double>(until - s.clock.now()).count()));
    }
    return summary;
}

} // namespace swarm::world
