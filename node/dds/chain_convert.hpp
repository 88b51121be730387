#pragma once
// swarm_msgs::ChainMessage ↔ sync::ChainMessage: the node side's only chain conversions.
#include "Swarm.h"
#include "node/chain/result.hpp"
#include "node/dds/lockstep_barrier.hpp"
#include "node/sync/messages.hpp"

#include <string_view>

namespace swarm::node {

/// Why a sample on swarm/chain is not a chain message.
enum class WireError {
    unknown_kind, ///< kind outside 0..7
    wrong_count,  ///< e.g. a new-block message without exactly one block
    unknown_call, ///< a transaction's call tag outside 0..2
    oversized,    ///< more blocks, transactions, locator hashes or holders than the protocol allows
    bad_steps,    ///< a countdown's steps below -1 (-1 alone means "not counting")
    bad_time,     ///< a transaction's at_ms or delay_ms below -1, on a call other than an arrival, or a delay without a
                  ///< time
};
std::string_view to_string(WireError e);

swarm_msgs::ChainMessage to_msg(const sync::ChainMessage& m);
chain::Result<sync::ChainMessage, WireError> from_msg(const swarm_msgs::ChainMessage& msg);

/// The clock's tick and the chain-message counts it relays for the lockstep barrier.
TickAnnouncement from_msg(const swarm_msgs::ClockTick& msg);

} // namespace swarm::node
