#pragma once
// What a robot proposes as Δt under glbs.imposed_delay: auto (issue 27), from what its own chain
// shows it.
//
// From R_sync's last arrival, Δt must cover that arrival's transaction reaching a sealer, up to a
// block period until it is sealed, and the ready block reaching every extinguisher, through the
// reorgs the swarm's forks bring on the way. A robot sees both kinds of delay in its own chain.
// For each recent height, its settle lag is how long after the block's timestamp its head took
// the block it holds there now: the block's transit to this robot when no fork contested the
// height, when the reorg came when one did. Over the last `window` heights it keeps the largest,
// and proposes period + 2 × that: one crossing for the transaction, one for the block.
//
// Pure: the robot's tree and its own clock in, once per control step. A block's timestamp is its
// sealer's clock; without a shared clock the lag takes in the two clocks' offset, as the trigger,
// which reads the same timestamps, does.
#include "node/chain/block_tree.hpp"

#include <cstdint>
#include <map>

namespace swarm::trigger {

class ChainLag {
public:
    struct Params {
        /// Heights below the head it looks back over: 32 blocks are about a minute at the paper's
        /// 2 s period, long enough to hold the fork of a group that met the rest a minute ago,
        /// short enough to forget the start, when nobody had met anybody.
        std::uint32_t window = 32;
        chain::TimestampMs period_ms = 2000; ///< the genesis's block period
    };

    explicit ChainLag(Params params);

    /// One control step: what its head holds now, at `now_ms` on the robot's own clock.
    void step(const chain::BlockTree& tree, chain::TimestampMs now_ms);
    /// A restarted robot's chain, reloaded from its store: when it got those blocks is lost with
    /// the process, so they count as on time and only what comes after is measured.
    void restore(const chain::BlockTree& tree);

    /// The largest settle lag over the window, 0 before the first block.
    chain::TimestampMs lag_ms() const;
    /// The Δt it proposes: period + 2 × lag_ms().
    chain::TimestampMs proposal_ms() const;

private:
    struct Held {
        chain::Hash hash{};
        chain::TimestampMs lag_ms = 0;
    };
    /// Takes the head's chain down to where it joins the last step's; `lag(stamp)` for each new block.
    template <class Lag> void take(const chain::BlockTree& tree, Lag lag);
    Params m_params;
    std::map<chain::BlockNumber, Held> m_heights; ///< the window's heights of the head's chain
};

} // namespace swarm::trigger
