#pragma once
// The ready state an extinguisher waits on, through reorgs (issue 23; docs/triggers.md "Ready on").
//
// The paper's robots wait on their head's ready block: when a reorg replaces it, even by a block
// with the same arrivals, the wait starts over from the new block's timestamp, and a robot that
// reorganised onto a chain that holds the arrivals only in its pool stops waiting. Robots that
// reorganise at different moments then shoot at different times: the extinguishers split.
//
// The ready *state* is what the ready block decided: the fire, R_sync and the extinguishers. A
// robot holds a state from the first head that is ready with it, and keeps it
//   - through a reorg onto a head ready with the same state (the wait keeps its start), and
//   - through a head that is not ready but contradicts nothing the state says (its arrivals are
//     members of the state's R_sync, its R_async, once switched, holds them, and its fire is the
//     same): the arrivals wait in the pool to be sealed again;
// it follows a head ready with another state, and lets go of a head that contradicts it.
// The wait is timed from the ready block that first brought the state to this robot, moved to
// an earlier block of the same state only when that one is at most a block period earlier and
// comes within a block period of the first (a sibling that fork choice resolves within a hop):
//   - two sibling blocks of one height then time every robot's wait alike (a7-d2-r07 of the geth
//     sweep split 0.5 s when each robot kept the sibling it saw first: 96 runs failed at
//     Δt = 30 s instead of 23);
//   - an earlier block that comes later, mid-wait (the majority's, after the fire group's),
//     would move the timer back past now and fire it at once, at each robot's own reorg tick
//     (seeds 5 and 15 of the default scenario split so, 11 s and 17 s into the wait).
// Both rules read only the head and the robot's clock, never Δt: the metrics replay every Δt
// from the times the node logs (state_ms).
//
// Pure: the robot's head in, the held state out, once per control step.
#include "node/chain/block_tree.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace swarm::trigger {

/// What a ready block decided, whatever block carries it.
struct ReadyState {
    chain::FireId fire = 0;
    chain::Location location;
    std::vector<chain::Address> r_sync;        ///< sorted: the arrival order past the extinguishers decides nothing
    std::vector<chain::Address> extinguishers; ///< sorted
    friend bool operator==(const ReadyState&, const ReadyState&) = default;
};

/// The head's ready state, if its counted fire is ready.
std::optional<ReadyState> ready_state_of(const chain::ChainState& head);
/// A state's name on the wire (a countdown's ready_block under ready_on: state) and in the logs.
chain::Hash digest(const ReadyState& state);

class ReadyHold {
public:
    /// `sibling_ms`: a block of the held state at most this much earlier, seen at most this long
    /// after the first, moves the wait (the chain's block period).
    explicit ReadyHold(chain::TimestampMs sibling_ms = 2000) : m_sibling_ms(sibling_ms) {}

    struct Held {
        ReadyState state;
        chain::Hash digest{};
        chain::TimestampMs since_ms = 0;          ///< the timestamp of the ready block that first brought it
        std::optional<chain::BlockNumber> number; ///< the head's ready block's, while the head is ready with it
        friend bool operator==(const Held&, const Held&) = default;
    };

    /// One step: what the robot holds after seeing `head` when its own clock reads `now_ms`.
    const std::optional<Held>& step(const chain::BlockTree& head, chain::TimestampMs now_ms);
    const std::optional<Held>& held() const { return m_held; }

    /// True iff `head` (not ready, or ready with another state) says something `state` cannot
    /// become: an arrival outside its R_sync, an R_async without one of its members, another fire.
    static bool contradicts(const chain::ChainState& head, const ReadyState& state);

private:
    chain::TimestampMs since(const chain::Hash& digest, chain::TimestampMs ts, chain::TimestampMs now_ms);

    struct Seen {
        chain::Hash digest{};
        chain::TimestampMs since_ms = 0; ///< what the wait is timed from
        chain::TimestampMs first_ms = 0; ///< the robot's clock when it first held the state
    };
    chain::TimestampMs m_sibling_ms;
    std::optional<Held> m_held;
    std::vector<Seen> m_seen; ///< every state seen ready: a handful per run
};

} // namespace swarm::trigger
