#pragma once
// Chain sync, the protocol that keeps a robot's chain: the block tree, the tx pool and the sealing
// schedule; it relays new blocks and transactions to the neighbours that lack them, beacons its
// status, and catches up from a neighbour that is ahead (geth's eth protocol, cut to a radio).
#include "common/rng.hpp"
#include "node/chain/block_tree.hpp"
#include "node/chain/tx_pool.hpp"
#include "node/sync/chain_sync_messages.hpp"
#include "node/sync/messages.hpp"
#include "node/sync/protocol.hpp"
#include "node/sync/step_report.hpp"

#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace swarm::sync {

struct ChainSyncParams {
    Tick status_interval = 10;         ///< ticks between status beacons to each neighbour
    std::uint32_t batch_blocks = 32;   ///< blocks per catch-up answer
    Tick request_timeout = 20;         ///< ticks before an unanswered GetBlocks may be repeated
    std::size_t max_pool_on_meet = 32; ///< pending transactions handed to a neighbour on meeting
    /// No sealing from this sim time on: ends an experiment cleanly (every block in flight still
    /// propagates) and lets tests wait for the swarm to settle. Default: never stop.
    chain::TimestampMs seal_until = std::numeric_limits<chain::TimestampMs>::max();
};

/// A stored block that a restarted node could not take back (ChainSync::restore).
struct RestoreFailure {
    std::size_t index = 0; ///< in the stored order, from 0
    chain::AddStatus status = chain::AddStatus::invalid;
    std::optional<chain::Rejection> rejection; ///< when invalid
};
std::string to_string(const RestoreFailure& f);

class ChainSync {
public:
    ChainSync(const chain::Genesis& genesis, const chain::Address& self, std::size_t robots, Rng rng,
              ChainSyncParams params);

    void on(StepContext& c, RobotId from, const Status& m, StepReport& report);
    void on(StepContext& c, RobotId from, const NewBlock& m, StepReport& report);
    void on(StepContext& c, RobotId from, const NewTransaction& m, StepReport& report);
    void on(StepContext& c, RobotId from, const GetBlocks& m, StepReport& report);
    void on(StepContext& c, RobotId from, const Blocks& m, StepReport& report);

    /// After the inbox: the future blocks whose time has come, the requests to peers that left,
    /// and the own transactions submitted since the last step, relayed and reported.
    void after_inbox(StepContext& c, StepReport& report);
    /// Last in a step: a block sealed when due, then greetings and beacons, which name the head
    /// the step ended on.
    void seal_and_beacon(StepContext& c, StepReport& report);

    /// The controller's call, signed with the next nonce and pooled (SyncNode::submit).
    chain::Transaction submit(const chain::Genesis& genesis, const chain::KeyPair& key, const chain::Call& call);
    /// A restarted node's stored chain (SyncNode::restore).
    [[nodiscard]] std::optional<RestoreFailure> restore(const std::vector<Block>& blocks);

    const chain::BlockTree& tree() const { return m_tree; }
    const chain::TxPool& pool() const { return m_pool; }

private:
    // What this node knows about one robot of the swarm, as a peer of chain sync.
    struct Peer {
        std::optional<Status> status;     // its last beacon
        std::optional<Tick> requested_at; // an outstanding GetBlocks, sent at this tick
    };
    // Where a block came from: decides what to do when it is an orphan or accepted.
    enum class Origin { relay, catch_up, timed };

    void on_add(StepContext& c, const chain::AddResult& result, const Hash& hash, const Block& block, RobotId sender,
                Origin origin, StepReport& report);
    void on_head_change(StepContext& c, const chain::HeadChange& change, StepReport& report);
    bool ahead_of_us(const Status& status) const;
    std::vector<Hash> locator(const std::optional<Hash>& resume) const;
    void request_blocks(StepContext& c, RobotId peer, const std::optional<Hash>& resume);
    /// What `make()` returns (a block or a transaction, `hash` its hash) to every neighbour not
    /// known to have it; made only when one lacks it.
    template <class MakePayload> void relay(StepContext& c, const Hash& hash, const MakePayload& make);
    Status own_status() const;

    ChainSyncParams m_params;
    chain::Address m_self;
    chain::BlockTree m_tree;
    chain::TxPool m_pool;
    chain::SealingSchedule m_schedule;
    std::vector<Peer> m_peers; // by robot id
    // The first block accepted per parent and sealer. An honest sealer seals once on a head; at
    // one height on two parents it may (after a reorg), so equivocation is two children of one parent.
    std::map<std::pair<Hash, chain::Address>, Hash> m_sealed_at;
    std::vector<Transaction> m_submitted; // since the last step
    bool m_resyncing = false;             // restored, and no neighbour has shown it is not ahead of us yet
};

} // namespace swarm::sync
