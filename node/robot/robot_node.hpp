#pragma once
// One robot's whole mind, pure: the behaviour controller and the chain node, stepped once per
// tick. Both the DDS node process and the in-process runner drive this same object, which is
// why their event logs can be byte-identical.
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/controller.hpp"
#include "node/net/delivery.hpp"
#include "node/robot/event_log.hpp"
#include "node/robot/faulty_mind.hpp"
#include "node/robot/local_clock.hpp"
#include "node/sync/sync_node.hpp"
#include "node/trigger/chain_lag.hpp"
#include "node/trigger/trigger.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swarm::robot {

struct RobotStep {
    Actuation actuation;
    std::vector<sync::ChainMessage> outbox;
    std::string event_line; ///< "" when nothing happened
};

/// What the robot's own chain head says about the first fire, as the controller sees it.
controller::GlbsView glbs_view(const chain::ChainState& head, const chain::Address& self);
/// glbs.ready_on: state: the roles `state` gives this robot, over its head's view.
void hold_roles(controller::GlbsView& view, const trigger::ReadyState& state, const chain::Address& self);
/// Marks which of the robot's requests still wait in its pool (not yet on its head chain).
void mark_pending(controller::GlbsView& view, const std::vector<chain::Transaction>& own_pending);

class RobotNode {
public:
    /// `minds`: a Byzantine robot's faulty minds, none for an honest one: run::make_robot gives
    /// each robot those of the config's `byzantine`.
    RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key,
              FaultyMinds minds);

    /// Tick `sensors.tick`: the chain messages the transport brought since the last tick (sent
    /// during the previous one) go through the network model; what it delivers now goes to the
    /// chain node, then the controller runs on the resulting head; its requests become
    /// transactions, relayed from the next tick.
    RobotStep step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox);

    /// A restarted robot (issue 10): its chain from its block store, before its first step
    /// (SyncNode::restore: every block validated again, or the first refused one is returned).
    /// The controller starts afresh, as a rebooted robot's does, and takes its role from that
    /// chain; the event log goes on from that chain's head (its GLBS facts and blocks count as
    /// already logged).
    [[nodiscard]] std::optional<sync::RestoreFailure> restore(const std::vector<chain::Block>& blocks);

    const sync::SyncNode& chain() const { return m_chain; }
    RobotId id() const { return m_id; }

private:
    /// The controller's request, or for an arrival under glbs.witnesses > 1, a round of asking
    /// neighbours to attest it (sent by send_attested_arrival() once they answered).
    void request(const controller::ChainRequest& request, chain::TimestampMs now, RobotEvents& events);
    /// ready_on: state: the time an arrival carries, its first one's, and under imposed_delay:
    /// auto the Δt it proposes, its first one's too; neither otherwise.
    void stamp_arrival(chain::ConfirmArrival& arrival, chain::TimestampMs now, RobotEvents& events);
    void send_attested_arrival(chain::TimestampMs now, RobotEvents& events);
    /// Logs a call this robot submits as its request (the controller's, or an adversary's lie).
    static void note_request(const chain::Call& call, RobotEvents& events);

    RobotId m_id;
    chain::TimestampMs m_tick_ms;
    double m_tick_s;
    /// The robot's own clock (clock.drift), which stamps its blocks and times its shot; nullopt:
    /// the shared clock, world time.
    std::optional<LocalClock> m_clock;
    controller::Controller m_controller;
    /// The network between this robot and its links (lockstep); realtime runs take what DDS
    /// delivers, as a physical swarm would.
    std::optional<net::Delivery> m_network;
    sync::SyncNode m_chain;
    /// When this robot, an extinguisher, shoots (the genesis's trigger).
    trigger::Trigger m_trigger;
    /// The faulty minds of a Byzantine robot (config `byzantine`), one per kind; empty: honest.
    FaultyMinds m_minds;
    /// glbs.witnesses (the genesis's): above 1, an arrival goes out only with witnesses − 1
    /// neighbours' attestations, and this robot attests what its own sensor sees.
    std::uint32_t m_witnesses;
    std::optional<chain::FireId> m_arrival_wanted;            ///< asked for attestations, not yet sent
    std::map<chain::FireId, chain::TimestampMs> m_arrived_at; ///< ready_on: state: its first arrival at each fire
    std::optional<trigger::ChainLag> m_lag;                   ///< imposed_delay: auto: what it proposes
    std::map<chain::FireId, chain::TimestampMs> m_proposed;   ///< imposed_delay: auto: its first proposal at each fire
    controller::GlbsView m_view;                              ///< as of the previous tick
    std::optional<chain::Hash> m_held_state;        ///< glbs.ready_on: state: the held state's digest, previous tick
    std::optional<chain::TimestampMs> m_held_since; ///< and its state_ms
    GlbsBlocks m_blocks;                            ///< the head's switch and ready blocks, previous tick
    Actuation m_last_actuation;
};

} // namespace swarm::robot
