#pragma once
// The ready state an extinguisher waits on, through reorgs (issue 23; docs/triggers.md "Ready on").
//
// The paper's robots wait on their head's ready block: when a reorg replaces it, even by a block
// with the same arrivals, the wait starts over from the new block's timestamp, and a robot that
// reorganised onto a chain that holds the arrivals only in its pool stops waiting. Robots that
// reorganise at different moments then shoot at different times: the extinguishers split.
//
// The ready *state* is what the ready block decided: the fire, R_sync, the extinguishers, and
// when the wait starts, the latest of R_sync's own arrival times (ConfirmArrival::at_ms, signed
// by each arriving robot). Every block that carries the same arrivals carries the same state,
// the time included, whatever its own timestamp. A robot holds a state from the first head that
// is ready with it, and keeps it
//   - through a reorg onto a head ready with the same state, and
//   - through a head that is not ready but contradicts nothing the state says (its arrivals are
//     members of the state's R_sync, its R_async, once switched, holds them, and its fire is the
//     same): the arrivals wait in the pool to be sealed again;
// it follows a head ready with another state, and lets go of a head that contradicts it.
//
// Pure: the robot's head in, the held state out, once per control step.
#include "node/chain/block_tree.hpp"

#include <optional>
#include <vector>

namespace swarm::trigger {

/// What a ready block decided, whatever block carries it.
struct ReadyState {
    chain::FireId fire = 0;
    chain::Location location;
    std::vector<chain::Address> r_sync;        ///< sorted: the arrival order past the extinguishers decides nothing
    std::vector<chain::Address> extinguishers; ///< sorted
    chain::TimestampMs since_ms = 0;           ///< the latest arrival time of R_sync: the wait starts here
    /// imposed_delay: auto: the Δt R_sync's proposals chose (chain::chosen_delay_ms()), like the
    /// time the same on every block with these arrivals.
    std::optional<chain::TimestampMs> delay_ms{};
    friend bool operator==(const ReadyState&, const ReadyState&) = default;
};

/// The head's ready state, if its counted fire is ready (under ready_on: state: its arrivals are timed).
std::optional<ReadyState> ready_state_of(const chain::ChainState& head);
/// A state's name on the wire (a countdown's ready_block under ready_on: state) and in the logs.
chain::Hash digest(const ReadyState& state);

class ReadyHold {
public:
    struct Held {
        ReadyState state;
        chain::Hash digest{};
        std::optional<chain::BlockNumber> number; ///< the head's ready block's, while the head is ready with it
        /// The timestamp of the ready block that first carried the state to this robot (kept
        /// through reorgs that keep the state): where a robot that learns late waits from.
        chain::TimestampMs block_ms = 0;
        friend bool operator==(const Held&, const Held&) = default;
    };

    /// One step: what the robot holds after seeing `head`.
    const std::optional<Held>& step(const chain::BlockTree& head);
    const std::optional<Held>& held() const { return m_held; }

    /// True iff `head` (not ready, or ready with another state) says something `state` cannot
    /// become: an arrival outside its R_sync, an R_async without one of its members, another fire.
    static bool contradicts(const chain::ChainState& head, const ReadyState& state);

private:
    std::optional<Held> m_held;
};

} // namespace swarm::trigger
