#pragma once
// When an extinguisher shoots: the last step of the S-GLBS, chosen by the genesis's trigger
// (glbs.trigger; issue 14, docs/triggers.md). Pure: a robot's head and the countdowns its
// neighbours said in, "shoot now" and what to say out, once per control step.
//
//   paper        the ready block's timestamp + Δt, read on the robot's own clock (Section 4.2).
//                Needs a shared clock and a Δt, chosen by hand, that covers t_s2 → t_s3.
//                Under ready_on: state, the later of the held state's since_ms + Δt and the
//                ready block that brought the state + min(Δt, one block period) (trigger_ms()).
//   chain_paced  the robot's head holds block ready + k (k = trigger_blocks). Every robot counts
//                the same blocks, so no clock is read; the shots spread as one block spreads.
//                A sealer holds its own block at once, its neighbours one transit later, so the
//                sealer waits one nominal transit (hop_steps) before it shoots.
//   local        a gated min-countdown flood among R_sync. A member whose head is ready says, every
//                step, the signed holdings of the ready block it has of the extinguishers. Once it
//                has every extinguisher's, its gate opens: it starts a countdown of horizon_steps;
//                a neighbour's countdown c, heard one hop later, counts as c − hop_steps; each
//                robot keeps the least and shoots at 0. It takes a count only from a signed member
//                of its R_sync, only once its own gate is open, and never more than slack_steps
//                below its own gate's count: a lower one is taken down to that floor only
//                (issue 23).
//                The wait is the swarm's own sync delay, not a Δt: the countdown starts only once
//                every extinguisher is known to hold the block. Robots that hear each other over
//                hops of nominal transit shoot in one step; a slower hop delays only until a copy
//                at nominal transit arrives (one is said every step).
//
// Control steps are the robot's own timer (one per tick of its control loop), as every other
// controller timer; no step number is ever compared between robots.
#include "node/chain/block_tree.hpp"
#include "node/sync/messages.hpp"
#include "node/trigger/ready_hold.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace swarm::trigger {

/// Block timestamps are whole milliseconds; a tick's sim time is k × tick in floating point.
/// Anything closer than a microsecond is the same instant, so every robot agrees on the paper's
/// trigger tick (and the metrics, which replay it, with them).
inline constexpr double same_instant = 1e-6; // s

/// True iff a clock reading `clock_s` has come to `time_ms`.
inline bool reached(double clock_s, std::uint64_t time_ms)
{
    return clock_s + same_instant >= static_cast<double>(time_ms) / 1000.0;
}

struct Params {
    chain::Trigger kind = chain::Trigger::paper;
    std::uint32_t blocks = chain::ContractParams::default_trigger_blocks; ///< chain_paced: k
    /// One hop's nominal transit in control steps: the network model's transit without jitter or
    /// queueing (a message sent in step s is heard in step s + hop_steps).
    Tick hop_steps = 1;
    /// local: the countdown's start. Long enough for the go to cross the robots at the fire and
    /// for a copy at nominal transit to arrive.
    Tick horizon_steps = 3;
    /// local: the most a member's gate may open before this robot's (the horizon less one hop):
    /// a count heard never takes this robot's more than this below what its own gate says.
    Tick slack_steps = 2;
    /// block: wait on the head's ready block (the paper); state: on the ready state it decided,
    /// through reorgs (ready_hold.hpp). A countdown then names the state's digest as its block.
    chain::ReadyOn ready_on = chain::ReadyOn::block;
    std::uint64_t imposed_delay_ms = 10'000; ///< Δt, for the paper's trigger under ready_on: state
    std::uint64_t period_ms = 2000;          ///< the chain's block period (the genesis's)
};

/// The paper's trigger time under ready_on: state, for a state whose wait starts at `since_ms`
/// and that came to the robot in a ready block stamped `block_ms`:
///   max(since_ms + Δt, block_ms + min(Δt, period)).
/// The first term is the same on every fork. The second keeps a robot whose group stalled for
/// longer than Δt (its arrivals sealed only when it met the majority) from shooting the moment
/// it learns, a hop before its neighbours: it waits a block period from the block that brought
/// the state, long enough for that block to cross the robots at the fire. Both grow with Δt, so
/// a longer Δt never brings a shot forward; once Δt ≥ block_ms − since_ms + period on every
/// fork, the time is the same on all of them; and it is never later than the paper's
/// block_ms + Δt.
/// Inline: swarm-metrics replays it without the node's libraries.
inline std::uint64_t trigger_ms(std::uint64_t since_ms, std::uint64_t block_ms, std::uint64_t delay_ms,
                                std::uint64_t period_ms)
{
    return std::max(since_ms + delay_ms, block_ms + std::min(delay_ms, period_ms));
}

/// The trigger's parameters for a genesis's contract and a network model whose one-hop transit
/// is between `min_transit` and `max_transit` steps.
Params params_for(const chain::ContractParams& contract, Tick min_transit, Tick max_transit);

/// local: countdowns heard for this robot's ready block that it would not take (issue 23).
struct Refused {
    std::uint32_t outsider = 0; ///< signed by a robot outside its R_sync
    std::uint32_t too_low = 0;  ///< a count below what its own gate and one slow hop allow
    bool empty() const { return outsider == 0 && too_low == 0; }
};

struct Step {
    bool shoot = false;                       ///< the S-GLBS is on for this robot
    std::optional<sync::Countdown> say{};     ///< local: to every neighbour during this step (signed on the way out)
    std::optional<std::uint32_t> countdown{}; ///< local: the steps left, once counting
    Refused refused{};
};

class Trigger {
public:
    Trigger(Params params, chain::Address self);

    /// One control step, after the chain node's: `head` is the robot's tree, `clock_s` what its
    /// own clock reads, `heard` the countdowns its neighbours' messages delivered in this step.
    Step step(const chain::BlockTree& head, double clock_s,
              const std::vector<std::pair<RobotId, sync::Countdown>>& heard);

    const Params& params() const { return m_params; }
    /// ready_on: state: the ready state this robot waits on (none under ready_on: block).
    const std::optional<ReadyHold::Held>& held() const { return m_hold.held(); }

private:
    struct Ready {
        chain::FireId fire = 0;
        chain::Hash block{};                      ///< the ready block, or under ready_on: state the state's digest
        std::optional<chain::BlockNumber> number; ///< the head's ready block's; none while a state is held without it
        std::optional<chain::TimestampMs> trigger_ms; ///< paper: timestamp + Δt
        std::vector<chain::Address> extinguishers;
        std::vector<chain::Address> r_sync;
        friend bool operator==(const Ready&, const Ready&) = default;
    };
    std::optional<Ready> ready_of(const chain::BlockTree& head);
    bool chain_paced(const chain::BlockTree& head, const Ready& ready);
    Step local(const Ready& ready, const std::vector<std::pair<RobotId, sync::Countdown>>& heard);

    Params m_params;
    chain::Address m_self;
    ReadyHold m_hold;             ///< ready_on: state only
    Tick m_step = 0;              ///< control steps taken
    std::optional<Ready> m_ready; ///< the head's ready block as of the last step
    // chain_paced
    std::optional<Tick> m_due; ///< the step to shoot at, once the head held block ready + k
    // local
    std::map<chain::Address, chain::Signature>
        m_holders;                        ///< extinguishers whose signed holding of m_ready's block it has
    std::optional<Tick> m_gate;           ///< the step its own gate opened
    std::optional<std::uint32_t> m_count; ///< steps left, once counting
    Tick m_steps_at_zero = 0;             ///< steps since the count reached 0
};

} // namespace swarm::trigger
