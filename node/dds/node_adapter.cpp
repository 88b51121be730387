#include "node/dds/node_adapter.hpp"

#include "SwarmPubSubTypes.h"
#include "msgs/convert.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"

#include <cstdio>
#include <optional>

namespace swarm::node {

using dds::Mailbox;

namespace {

/// What the listeners hand to the main loop: the newest clock tick and the newest own readings.
struct Inbox {
    std::optional<swarm_msgs::Tick> tick;
    std::optional<swarm_msgs::Sensors> sensors;
    bool world_seen = false;
    bool world_lost = false;
};

} // namespace

struct NodeAdapter::Impl {
    Impl(const ScenarioConfig& cfg, RobotId robot)
        : config(cfg), id(robot), controller(cfg, robot),
          participant(dds::ParticipantOptions{cfg.dds.domain, "swarm-node-" + std::to_string(robot),
                                              static_cast<int>(robot) + 1, cfg.swarm.robots + 8}),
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
          sensors_reader(participant, topics::sensors, dds::TopicQos{1, 1, true, dds::robot_partition(robot)},
                         [this](swarm_msgs::Sensors&& s) {
                             if (s.robot_id() == id)
                                 mailbox.post([&] { inbox.sensors = std::move(s); });
                         }),
          actuation_writer(participant, topics::actuation, dds::TopicQos{})
    {
    }

    ScenarioConfig config;
    RobotId id;
    controller::Controller controller;
    Mailbox mailbox;
    Inbox inbox;
    dds::Participant participant;
    dds::Reader<swarm_msgs::Tick, swarm_msgs::TickPubSubType> tick_reader;
    dds::Reader<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType> sensors_reader;
    dds::Writer<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType> actuation_writer;
};

NodeAdapter::NodeAdapter(const ScenarioConfig& config, RobotId id) : m_impl(new Impl(config, id)) {}

NodeAdapter::~NodeAdapter() { delete m_impl; }

NodeExit NodeAdapter::run()
{
    auto& s = *m_impl;
    const auto& stop = dds::stop_requested();

    // Announce readiness once the clock and the own sensors can reach us; the world starts
    // tick 0 only when every robot is ready.
    while (!stop && (s.tick_reader.matched() == 0 || s.sensors_reader.matched() == 0))
        s.mailbox.wait(0.05, [] { return false; });
    s.actuation_writer.write(dds::to_msg(s.id, -1, Actuation{}, 0));

    std::int64_t last_done = -1;
    while (!stop) {
        std::optional<swarm_msgs::Sensors> sensors;
        bool final_tick = false;
        bool lost = false;
        s.mailbox.wait(0.1, [&] {
            const auto& in = s.inbox;
            lost = in.world_lost;
            final_tick = in.tick && in.tick->final_tick();
            // A tick is ready when the clock has reached it and its readings are here (the two
            // topics arrive in either order). In realtime mode older ticks are simply skipped.
            if (in.tick && in.sensors && static_cast<std::int64_t>(in.sensors->tick()) > last_done &&
                in.tick->tick() >= in.sensors->tick() && !in.tick->final_tick())
                sensors = in.sensors;
            return lost || final_tick || sensors.has_value();
        });
        if (final_tick)
            return NodeExit::finished;
        if (lost) {
            std::fprintf(stderr, "swarm-node %u: lost the world; exiting\n", s.id);
            return NodeExit::world_lost;
        }
        if (!sensors)
            continue;
        const auto readings = dds::from_msg(*sensors);
        const auto actuation = s.controller.step(readings);
        last_done = static_cast<std::int64_t>(readings.tick);
        s.actuation_writer.write(dds::to_msg(s.id, last_done, actuation, 0));
    }
    return NodeExit::stopped;
}

} // namespace swarm::node
