#pragma once
// A Byzantine robot's faulty mind (issue 13), pure: the robot runs its honest chain node and
// controller, and the adversary, a robot::FaultyMind given to it where it is built, then
// rewrites what the node sends and adds lies of its own.
// Chain-level kinds, by what an honest neighbour sees:
//   forged_seal  every block it sealed goes out claiming the in-turn sealer, heavier (difficulty
//                2), but signed with its own key: a seal that does not verify.
//   out_of_turn  a block on its head every tick, whatever the period and the recent-signer rule
//                allow: valid when Clique allows one, refused otherwise.
//   spam         valid transactions every tick, as many as its own pool takes.
//   withhold     no block ever leaves it: neither its own nor a relay nor a catch-up answer.
//   equivocate   two blocks at each height it seals, valid both, each to half of its neighbours.
// A lie in a valid transaction:
//   false_fire   at its first tick it reports a fire where it stands, where it sees none. The
//                defence: glbs.witnesses = 2, a fire counts only once a second robot reports it
//                from its own sighting.
//   false_arrival  as soon as its chain puts it in R_async, and every 2 s until its arrival
//                counts, it confirms its arrival wherever it is, with whatever attestations its
//                neighbours gave it, and it never goes to the fire: its controller is told it is
//                not in R_async, so it keeps searching. The defence: glbs.witnesses = 2, an
//                arrival counts only with a neighbour's signed range-and-bearing attestation
//                that it is at the fire.
// A lie in a signed message of its own:
//   false_countdown  a member of R_sync under the local trigger that says, signed, that the shot
//                is now (a count of 0) from its first countdown on, to make the others shoot
//                before every extinguisher holds the ready block. The defence (node/trigger): a
//                count only from a member of R_sync, only once the receiver's own gate is open,
//                and never more than one slow hop below its own gate's count.
//   false_delay  a member of R_sync under glbs.imposed_delay: auto whose arrival proposes a Δt of
//                0, to make the robots at the fire shoot the moment the ready block comes, before
//                it has crossed them. The defence (chain::chosen_delay_ms()): the upper median of
//                R_sync's proposals, which fewer than half of R_sync can move only within the
//                honest proposals, clamped to the genesis's bounds.
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/robot/faulty_mind.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::byzantine {

using robot::Deeds;

class Adversary final : public robot::FaultyMind {
public:
    Adversary(ByzantineKind kind, chain::Genesis genesis, chain::KeyPair key);

    ByzantineKind kind() const { return m_kind; }

    std::vector<chain::Call> before_step(sync::SyncNode& node, const SensorReadings& sensors, chain::TimestampMs now,
                                         Deeds& deeds) override;
    /// A false arriver's body stays away (without it, its honest controller went to the fire
    /// anyway and shot there, and the lie only moved it up the arrival order).
    void mislead(controller::GlbsView& view) const override;
    void countdown(sync::Countdown& say, Deeds& deeds) const override;
    void arrival(chain::ConfirmArrival& arrival, Deeds& deeds) const override;
    /// Added messages take sequence numbers from a range of their own, above any an honest node
    /// reaches.
    void after_step(const sync::SyncNode& node, Tick tick, chain::TimestampMs now,
                    const std::vector<RobotId>& neighbours, const sync::StepReport& report,
                    std::vector<sync::ChainMessage>& outbox, Deeds& deeds) override;

private:
    sync::ChainMessage extra(const sync::SyncNode& node, RobotId to, Tick tick, sync::Payload payload);
    chain::Block forged(const chain::Block& own) const;
    std::vector<chain::Call> claim_arrival(sync::SyncNode& node, Tick tick, chain::TimestampMs now, Deeds& deeds);

    ByzantineKind m_kind;
    chain::Genesis m_genesis;
    chain::KeyPair m_key;
    std::uint32_t m_seq = 0x8000'0000u;
    bool m_lied = false;           ///< false_fire: the report went out
    std::optional<Tick> m_claimed; ///< false_arrival: the tick of its last claim
};

/// Robot `id`'s faulty minds, one per kind the config's `byzantine` gives it; none for an honest
/// robot.
robot::FaultyMinds faulty_minds(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id,
                                const chain::KeyPair& key);

} // namespace swarm::byzantine
