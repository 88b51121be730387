#pragma once
// Where a faulty mind acts on an honest robot's tick. RobotNode calls these at five points of its
// step; an honest robot has no faulty mind, and a Byzantine one gets its minds from the edge that
// builds it (node/byzantine, composed in run/): the honest robot knows no liar.
#include "common/robot_io.hpp"
#include "node/chain/contract.hpp"
#include "node/controller/glbs_view.hpp"
#include "node/robot/event_log.hpp"
#include "node/sync/sync_node.hpp"

#include <memory>
#include <vector>

namespace swarm::robot {

class FaultyMind {
public:
    virtual ~FaultyMind() = default;

    /// Before the node's step: what it submits through the node (spam, a false report). Returns
    /// the lies the controller could have told (a report, an arrival), which the robot logs as
    /// its requests, as it logs the controller's: the metrics read them.
    virtual std::vector<chain::Call> before_step(sync::SyncNode& node, const SensorReadings& sensors,
                                                 chain::TimestampMs now, Deeds& deeds) = 0;
    /// What the robot's own controller is told of the GLBS.
    virtual void mislead(controller::GlbsView& view) const = 0;
    /// What the robot's trigger says to its neighbours, before the node signs it.
    virtual void countdown(sync::Countdown& say, Deeds& deeds) const = 0;
    /// What the robot's arrival says, before the node signs it (its time, its proposed Δt).
    virtual void arrival(chain::ConfirmArrival& arrival, Deeds& deeds) const = 0;
    /// After the node's step: rewrites its outbox. `neighbours` are the peers of this tick,
    /// sorted; `report` says which blocks the node sealed.
    virtual void after_step(const sync::SyncNode& node, Tick tick, chain::TimestampMs now,
                            const std::vector<RobotId>& neighbours, const sync::StepReport& report,
                            std::vector<sync::ChainMessage>& outbox, Deeds& deeds) = 0;
};

using FaultyMinds = std::vector<std::unique_ptr<FaultyMind>>;

} // namespace swarm::robot
