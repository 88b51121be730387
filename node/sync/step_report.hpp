#pragma once
// What one step of a robot's chain node did (SyncNode::step), for the event log: what the peer
// layer refused and what each protocol did.
#include "common/robot_io.hpp"
#include "node/chain/block_tree.hpp"
#include "node/chain/transaction.hpp"
#include "node/chain/tx_pool.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::sync {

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
        chain::Hash head{};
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
    std::vector<chain::Hash> sealed;      ///< blocks this node sealed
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

} // namespace swarm::sync
