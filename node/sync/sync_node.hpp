#pragma once
// One robot's chain node as a pure state machine: inbox in, outbox out, once per tick. It owns
// the block tree, the tx pool and the sealing schedule; it relays new blocks and transactions to
// linked neighbours, beacons its status, and catches up from a neighbour that is ahead.
#include "common/rng.hpp"
#include "node/chain/block_tree.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/tx_pool.hpp"
#include "node/sync/known_set.hpp"
#include "node/sync/messages.hpp"

#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace swarm::sync {

struct SyncParams {
    Tick status_interval = 10;           ///< ticks between status beacons to each neighbour
    std::uint32_t batch_blocks = 32;     ///< blocks per catch-up answer
    Tick request_timeout = 20;           ///< ticks before an unanswered GetBlocks may be repeated
    std::size_t known_per_peer = 1024;   ///< hashes remembered per peer (sent to or heard from)
    std::size_t max_inbox_per_peer = 64; ///< messages processed per peer per tick; the rest dropped
    std::size_t max_pool_on_meet = 32;   ///< pending transactions handed to a neighbour on meeting
    Tick link_history = 64;              ///< ticks of own neighbour sets kept to check senders
    /// No sealing from this sim time on: ends an experiment cleanly (every block in flight still
    /// propagates) and lets tests wait for the swarm to settle. Default: never stop.
    chain::TimestampMs seal_until = std::numeric_limits<chain::TimestampMs>::max();
};

/// Why a message from a peer was not used. Counted by name in the node's event log.
enum class DropReason {
    not_linked,          ///< the delivery rule (docs/network.md): sender was not linked at the sending tick
    misaddressed,        ///< receiver is not this node, or sender is this node
    unknown_sender,      ///< not a robot of this swarm
    flood,               ///< over max_inbox_per_peer in one tick
    invalid_block,       ///< refused by the block tree (reason in the rejection)
    invalid_transaction, ///< refused by the context-free transaction check
    unsolicited,         ///< a Blocks or attestation answer nobody asked this peer for
    invalid_attestation, ///< an attestation answer not signed by a sealer, or not about this node
    invalid_countdown,   ///< a countdown whose signer or a holder is no sealer, or whose signature fails
};
std::string_view to_string(DropReason r);

/// What happened during one step, for the event log.
struct StepReport {
    struct HeadMove {
        Hash head{};
        chain::BlockNumber height = 0;
        bool reorg = false;
    };
    struct Rejected {
        RobotId sender = 0;
        DropReason reason = DropReason::not_linked;
        std::string detail; ///< e.g. the block tree's rejection name
    };
    /// An own transaction that the new head chain includes but whose call failed (Ethereum
    /// semantics: included, nonce consumed, state unchanged).
    struct Reverted {
        std::uint64_t nonce = 0;
        chain::Call call;
        chain::CallError reason = chain::CallError::unknown_fire;
    };
    std::vector<HeadMove> head_changes;
    std::vector<Reverted> reverted;
    std::vector<Hash> sealed;             ///< blocks this node sealed
    std::vector<chain::Transaction> sent; ///< own transactions submitted since the last step
    std::size_t messages_in = 0;          ///< delivered to this node (before checks)
    std::size_t messages_out = 0;
    std::vector<Rejected> dropped;
    /// A sealer seen to sign two blocks on one parent (both valid: Clique cannot refuse either).
    struct Equivocation {
        chain::Address sealer{};
        chain::BlockNumber height = 0;
    };
    std::vector<Equivocation> equivocations;
    /// Received transactions the pool refused for its limits (sender_full, pool_full), by reason:
    /// not the peer's fault, so counted rather than dropped as invalid.
    std::map<chain::PoolError, std::uint64_t> pool_refused;
};

/// A stored block that a restarted node could not take back (SyncNode::restore).
struct RestoreFailure {
    std::size_t index = 0; ///< in the stored order, from 0
    chain::AddStatus status = chain::AddStatus::invalid;
    std::optional<chain::Rejection> rejection; ///< when invalid
};
std::string to_string(const RestoreFailure& f);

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
    chain::Transaction submit(const chain::Call& call);

    /// A restarted node's chain: the blocks its block store kept, in the order its tree accepted
    /// them, added again with every rule of a received block (seal, Clique, state root), each at
    /// its own timestamp. Every one must be accepted: nullopt, or the first that was not (the
    /// store is then not this node's chain, and the caller refuses it). Call before the first
    /// step. The node then seals only once a neighbour's status shows it is not behind (as geth's
    /// miner waits for its downloader), so that it does not fork off a stale head.
    [[nodiscard]] std::optional<RestoreFailure> restore(const std::vector<Block>& blocks);

    // Attestations (issue 13's defence against a false arrival).

    /// Where this robot's range-and-bearing sensor sees each neighbour during the coming step, in
    /// the common frame: what it attests when a neighbour asks.
    void see(std::map<RobotId, chain::Location> sightings) { m_sightings = std::move(sightings); }
    /// Asks every neighbour, in the next step, to attest that it sees this robot (at `fire`).
    void request_attestations(chain::FireId fire);
    /// The attestations of this robot at `fire` that neighbours answered, taken at `since` or
    /// later, the newest of each attester, in attester order.
    std::vector<chain::Attestation> attestations(chain::FireId fire, chain::TimestampMs since) const;

    // The local trigger's countdowns (issue 14): carried and admitted like every message here,
    // judged by node/trigger.

    /// The countdowns the last step() delivered, by sender, in processing order.
    const std::vector<std::pair<RobotId, Countdown>>& countdowns() const { return m_countdowns; }
    /// `payload` to every neighbour of the last step(), sent during its tick after step()'s own
    /// messages (its seqs follow theirs).
    std::vector<ChainMessage> tell_neighbours(const Payload& payload);
    /// A countdown, signed as this node's (its own holding, then the whole).
    std::vector<ChainMessage> tell_neighbours(Countdown countdown);

    const chain::BlockTree& tree() const { return m_tree; }
    const chain::TxPool& pool() const { return m_pool; }
    RobotId id() const { return m_self; }
    const chain::Address& address() const { return m_key.address(); }

private:
    // What this node knows about one robot of the swarm, as a peer.
    struct Peer {
        std::optional<Status> status;     // its last beacon
        std::optional<Tick> requested_at; // an outstanding GetBlocks, sent at this tick
        KnownSet known;                   // hashes it sent us or we sent it
    };
    // Where a block came from: decides what to do when it is an orphan or accepted.
    enum class Origin { relay, catch_up, timed };
    void receive(const std::vector<ChainMessage>& inbox, StepReport& report);
    std::optional<DropReason> admit(const ChainMessage& msg, std::map<RobotId, std::size_t>& per_sender) const;
    bool linked_at(RobotId peer, Tick tick) const;
    bool is_neighbour(RobotId peer) const;
    void send(RobotId to, Payload payload);

    void on_status(RobotId from, const Status& status);
    void on_new_block(RobotId from, const Block& block, StepReport& report);
    void on_new_transaction(RobotId from, const Transaction& tx, StepReport& report);
    void on_get_blocks(RobotId from, const GetBlocks& request);
    void on_blocks(RobotId from, const Blocks& answer, StepReport& report);
    void on_attestation_request(RobotId from, const AttestationRequest& request);
    void on_attestation(RobotId from, const chain::Attestation& attestation, StepReport& report);

    void on_add(const chain::AddResult& result, const Hash& hash, const Block& block, RobotId sender, Origin origin,
                StepReport& report);
    void on_head_change(const chain::HeadChange& change, StepReport& report);
    void advance_time(StepReport& report);
    void seal_if_due(StepReport& report);
    void greet_and_beacon(Tick tick);

    bool ahead_of_us(const Status& status) const;
    std::vector<Hash> locator(const std::optional<Hash>& resume) const;
    void request_blocks(RobotId peer, const std::optional<Hash>& resume);
    void relay_block(const Hash& hash, const Block& block);
    void relay_transaction(const Hash& hash, const Transaction& tx);
    Status own_status() const;

    chain::Genesis m_genesis;
    RobotId m_self;
    std::size_t m_robots;
    chain::KeyPair m_key;
    SyncParams m_params;
    chain::BlockTree m_tree;
    chain::TxPool m_pool;
    chain::SealingSchedule m_schedule;

    std::vector<Peer> m_peers;                                   // by robot id
    std::deque<std::pair<Tick, std::vector<RobotId>>> m_history; // own neighbour sets, oldest first
    std::vector<RobotId> m_neighbours;                           // this tick's, sorted
    std::vector<RobotId> m_previous_neighbours;                  // the last step's, sorted
    // The first block accepted per parent and sealer. An honest sealer seals once on a head; at
    // one height on two parents it may (after a reorg), so equivocation is two children of one parent.
    std::map<std::pair<Hash, chain::Address>, Hash> m_sealed_at;
    std::vector<Transaction> m_submitted;               // since the last step
    std::map<RobotId, std::vector<Payload>> m_outbox;   // this step's, by receiver
    std::map<RobotId, chain::Location> m_sightings;     // this step's, by neighbour
    std::optional<chain::FireId> m_attestations_wanted; // asked for in the next step
    std::set<chain::FireId> m_attestations_asked;       // answers are taken for these fires only
    std::map<std::pair<chain::FireId, chain::Address>, chain::Attestation> m_attestations; // by fire, attester
    std::vector<std::pair<RobotId, Countdown>> m_countdowns;                               // the last step's, by sender
    Tick m_tick = 0;
    chain::TimestampMs m_now = 0;
    std::uint32_t m_seq = 0;
    bool m_resyncing = false; // restored, and no neighbour has shown it is not ahead of us yet
};

} // namespace swarm::sync
