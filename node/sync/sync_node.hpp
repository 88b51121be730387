#pragma once
// One robot's chain node as a pure state machine: inbox in, outbox out, once per tick. A stack:
// the peer layer (node/sync/peer_layer.hpp) admits and orders the inbox, numbers the outbox and
// remembers what each peer has; on it run three protocols, each owning its messages: chain sync
// (the block tree, the tx pool, sealing, relay, beacons, catch-up), attestation and the local
// trigger's countdown. This class composes them and fixes the order of a step.
#include "common/rng.hpp"
#include "node/chain/keys.hpp"
#include "node/sync/attestation.hpp"
#include "node/sync/chain_sync.hpp"
#include "node/sync/countdown.hpp"
#include "node/sync/messages.hpp"
#include "node/sync/peer_layer.hpp"
#include "node/sync/step_report.hpp"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace swarm::sync {

/// A node's parameters: its peer layer's and chain sync's.
struct SyncParams : PeerParams, ChainSyncParams {};

class SyncNode {
public:
    /// `robots`: the swarm size (valid sender ids are [0, robots)). `rng`: the sealer's stream.
    SyncNode(const chain::Genesis& genesis, RobotId self, std::size_t robots, chain::KeyPair key, Rng rng,
             SyncParams params = {});

    /// One tick. `neighbours`: robots linked to this one in this tick's link mask, sorted.
    /// `inbox`: the messages delivered at the start of this tick, any order. Returns the
    /// messages to send during this tick, each to one neighbour, seq increasing, ordered by
    /// receiver. `report` is overwritten with what happened during this tick.
    std::vector<ChainMessage> step(Tick tick, chain::TimestampMs now, const std::vector<RobotId>& neighbours,
                                   std::vector<ChainMessage> inbox, StepReport& report);

    /// The controller's call: signed with the next nonce and pooled; reported in
    /// StepReport::sent and relayed in the next step. Returns the signed transaction (a copy:
    /// the pool may drop or replace its own after a block includes it).
    chain::Transaction submit(const chain::Call& call) { return m_sync.submit(m_genesis, m_key, call); }

    /// A restarted node's chain: the blocks its block store kept, in the order its tree accepted
    /// them, added again with every rule of a received block (seal, Clique, state root), each at
    /// its own timestamp. Every one must be accepted: nullopt, or the first that was not (the
    /// store is then not this node's chain, and the caller refuses it). Call before the first
    /// step. The node then seals only once a neighbour's status shows it is not behind (as geth's
    /// miner waits for its downloader), so that it does not fork off a stale head.
    [[nodiscard]] std::optional<RestoreFailure> restore(const std::vector<Block>& blocks)
    {
        return m_sync.restore(blocks);
    }

    // Attestations (issue 13's defence against a false arrival).

    /// Where this robot's range-and-bearing sensor sees each neighbour during the coming step, in
    /// the common frame: what it attests when a neighbour asks.
    void see(std::map<RobotId, chain::Location> sightings) { m_attestations.see(std::move(sightings)); }
    /// Asks every neighbour, in the next step, to attest that it sees this robot (at `fire`).
    void request_attestations(chain::FireId fire) { m_attestations.request(fire); }
    /// The attestations of this robot at `fire` that neighbours answered, taken at `since` or
    /// later, the newest of each attester, in attester order.
    std::vector<chain::Attestation> attestations(chain::FireId fire, chain::TimestampMs since) const
    {
        return m_attestations.attestations(fire, since);
    }

    // The local trigger's countdowns (issue 14): carried and admitted like every message here,
    // judged by node/trigger.

    /// The countdowns the last step() delivered, by sender, in processing order.
    const std::vector<std::pair<RobotId, Countdown>>& countdowns() const { return m_countdowns.received(); }
    /// `payload` to every neighbour of the last step(), sent during its tick after step()'s own
    /// messages (its seqs follow theirs).
    std::vector<ChainMessage> tell_neighbours(const Payload& payload) { return m_peers.tell_neighbours(payload); }
    /// A countdown, signed as this node's (its own holding, then the whole).
    std::vector<ChainMessage> tell_neighbours(Countdown countdown);

    const chain::BlockTree& tree() const { return m_sync.tree(); }
    const chain::TxPool& pool() const { return m_sync.pool(); }
    RobotId id() const { return m_peers.self(); }
    const chain::Address& address() const { return m_key.address(); }

private:
    /// An admitted message, to the protocol that owns its kind.
    void dispatch(StepContext& c, const ChainMessage& msg, StepReport& report);

    chain::Genesis m_genesis;
    chain::KeyPair m_key;
    PeerLayer m_peers;
    ChainSync m_sync;
    Attestations m_attestations;
    Countdowns m_countdowns;
};

} // namespace swarm::sync
