#pragma once
// The node's event log: one JSON line per tick in which anything happened. The text is a pure
// function of the step's report, so the multi-process run and swarm-sim write the same bytes.
#include "node/net/delivery.hpp"
#include "node/sync/sync_node.hpp"
#include "node/trigger/trigger.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::robot {

/// What a faulty mind did in one tick, by name, for the event log ("forged": 2, ...).
using Deeds = std::vector<std::pair<std::string, std::uint64_t>>;

/// What the robot (rather than its chain node) did in a tick.
struct RobotEvents {
    std::vector<std::string> requests; ///< transactions the controller (or a Byzantine mind) asked for
    /// Where a report_fire request of the tick says the fire is: the metrics' t_a1 is the first
    /// report of the fire the swarm acts on, not of another one (a lie).
    std::optional<chain::Location> report_at;
    std::vector<std::string> glbs;      ///< GLBS facts that became true on the robot's head
    std::vector<std::string> glbs_lost; ///< facts a reorg took away
    /// The head's A-GLBS switch block, when it changed (nullopt inside: the head has none now).
    std::optional<std::optional<chain::Hash>> switch_block;
    /// The head's S-GLBS ready block, when it changed; ready_ms and trigger_ms come with it.
    std::optional<std::optional<chain::Hash>> ready_block;
    std::optional<chain::TimestampMs> ready_ms;   ///< the ready block's timestamp
    std::optional<chain::TimestampMs> trigger_ms; ///< the trigger time
    /// glbs.ready_on: state: the held ready state, when it or its time changed (nullopt inside:
    /// none held now); state_ms and state_block_ms come with it.
    std::optional<std::optional<chain::Hash>> ready_state;
    std::optional<chain::TimestampMs> state_ms;
    std::optional<chain::TimestampMs> state_block_ms;
    std::optional<chain::TimestampMs> state_delay_ms;    ///< imposed_delay: auto: the held state's Δt
    std::optional<chain::TimestampMs> delay_proposal_ms; ///< imposed_delay: auto: with its first arrival
    std::optional<Behaviour> behaviour;                  ///< the behaviour, when it changed
    std::optional<bool> water;                           ///< the water, when it changed
    net::DeliveryReport network;                         ///< incoming messages the network lost
    /// The local trigger's countdowns of the tick it would not take, by why (issue 23).
    trigger::Refused countdowns_refused;
    /// A Byzantine robot's deeds of the tick (node/robot/faulty_mind.hpp).
    Deeds byzantine;
    bool empty() const
    {
        return network.empty() && requests.empty() && glbs.empty() && glbs_lost.empty() && !switch_block &&
               !ready_block && !ready_state && !behaviour && !water && byzantine.empty() && countdowns_refused.empty();
    }
};

/// The head's A-GLBS switch block and S-GLBS ready block of the scenario's fire, if any.
struct GlbsBlocks {
    std::optional<chain::Hash> switch_block;
    std::optional<chain::Hash> ready_block;
    friend bool operator==(const GlbsBlocks&, const GlbsBlocks&) = default;
};
GlbsBlocks head_glbs_blocks(const chain::BlockTree& tree);

/// The name of a call in the log's request, tx and reverted lists.
std::string_view call_name(const chain::Call& call);

/// The line for `tick` (sim time `now_ms`), or "" when nothing happened. No trailing newline.
std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& report,
                       const RobotEvents& robot = {});

/// The last line a node writes: its final head (hash, height, total difficulty), its own address
/// and the head's GLBS facts, so that the metrics can follow the chain that won.
std::string final_line(Tick tick, const sync::SyncNode& chain);

} // namespace swarm::robot
