#pragma once
// The GLBS smart contract (paper, Sections 4.1-4.2): a deterministic
// state machine applied per transaction, in block order, with the block's number and timestamp.
//
//   ReportFire → ConfirmFire ×(r_async − 1) → A-GLBS switch (R_async fixed)
//              → ConfirmArrival ×r_sync (members of R_async only) → S-GLBS ready
//                (R_sync, extinguishers = first r_est arrivals, trigger time = ready block + Δt;
//                 under ready_on: state the r_est lowest addresses of R_sync)
//
// Every fire progresses on its own; several may be open at once.
#include "node/chain/encoding.hpp"
#include "node/chain/result.hpp"
#include "node/chain/types.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace swarm::chain {

/// Why the contract refused a call. A refused call "reverts": the contract state is unchanged
/// (the caller's nonce is still consumed, see ChainState).
enum class CallError {
    unknown_fire,           ///< no fire with that id
    duplicate_confirmation, ///< the caller already confirmed (or reported) this fire
    switch_already_on,      ///< the A-GLBS switch is on: a confirmation would not change R_async
    async_not_switched,     ///< an arrival before the A-GLBS switch
    not_in_r_async,         ///< an arrival from a robot outside R_async
    duplicate_arrival,      ///< the caller already confirmed its arrival at this fire
    already_ready,          ///< the S-GLBS is ready: an arrival would not change R_sync
    not_corroborated,       ///< a confirmation of a fire fewer than `witnesses` robots reported
    /// an arrival with fewer than `witnesses` − 1 attestations that put the caller at the fire
    /// (within same_fire_radius_mm, at most attestation_max_age_ms before the block)
    not_attested,
    /// ready_on: state: an arrival without its time, or timed after its own block: from the future
    arrival_time_out_of_range,
    /// imposed_delay: auto: an arrival without its proposed Δt
    no_delay_proposal,
};
std::string_view to_string(CallError e);

/// Where in the chain something happened.
struct BlockStamp {
    BlockNumber number = 0;
    TimestampMs timestamp_ms = 0; ///< the block's timestamp (sim time)
    friend bool operator==(const BlockStamp&, const BlockStamp&) = default;
};

// Events: what a successful call caused, for the node's log and the metrics.

/// A new fire; always followed by the reporter's FireConfirmed.
struct FireReported {
    FireId fire = 0;
    Location location;
    Address reporter{};
    friend bool operator==(const FireReported&, const FireReported&) = default;
};
struct FireConfirmed {
    FireId fire = 0;
    Address robot{};
    std::uint32_t confirmations = 0; ///< count including this one
    friend bool operator==(const FireConfirmed&, const FireConfirmed&) = default;
};
/// The A-GLBS switch is on (the paper's t_a2 starts once a robot holds this block).
struct AsyncSwitched {
    FireId fire = 0;
    std::vector<Address> r_async; ///< in confirmation order
    BlockStamp block;
    friend bool operator==(const AsyncSwitched&, const AsyncSwitched&) = default;
};
struct ArrivalConfirmed {
    FireId fire = 0;
    Address robot{};
    std::uint32_t arrivals = 0; ///< count including this one
    friend bool operator==(const ArrivalConfirmed&, const ArrivalConfirmed&) = default;
};
/// The S-GLBS is ready (the block that carries this is the paper's t_s2 block).
struct SyncReady {
    FireId fire = 0;
    std::vector<Address> r_sync;        ///< in arrival order
    std::vector<Address> extinguishers; ///< the first r_est of r_sync
    TimestampMs trigger_time_ms = 0;    ///< block.timestamp_ms + Δt
    BlockStamp block;
    friend bool operator==(const SyncReady&, const SyncReady&) = default;
};
using Event = std::variant<FireReported, FireConfirmed, AsyncSwitched, ArrivalConfirmed, SyncReady>;
/// One line for logs, e.g. "FireConfirmed fire=0 robot=1a2b3c4d confirmations=3".
std::string to_string(const Event& e);

/// A snapshot of one fire, for controllers and monitors (a copy: it stays valid when the
/// contract moves on or is replaced after a reorg).
struct FireView {
    FireId id = 0;
    Location location;
    Address reporter{};
    BlockStamp reported;
    std::vector<Address> reporters;             ///< robots that reported it from their own sighting, in order
    bool corroborated = false;                  ///< reported by params().witnesses robots: it counts
    std::vector<Address> confirmations;         ///< in order, the reporter first; equals r_async once switched
    std::optional<BlockStamp> switched;         ///< the block that turned the A-GLBS switch on
    std::vector<Address> r_async;               ///< empty until switched
    std::vector<Address> arrivals;              ///< in order; equals r_sync once ready
    std::vector<TimestampMs> arrived_ms;        ///< ready_on: state: each arrival's own time, in order
    std::vector<TimestampMs> proposed_ms;       ///< imposed_delay: auto: each arrival's proposed Δt, in order
    std::optional<BlockStamp> ready;            ///< the block that made the S-GLBS ready
    std::vector<Address> r_sync;                ///< empty until ready
    std::vector<Address> extinguishers;         ///< the first r_est of r_sync; empty until ready
    std::optional<TimestampMs> trigger_time_ms; ///< ready->timestamp_ms + Δt
    std::optional<TimestampMs> delay_ms;        ///< imposed_delay: auto: the Δt R_sync chose, once ready
    bool async_switched() const { return switched.has_value(); }
    bool sync_ready() const { return ready.has_value(); }
    friend bool operator==(const FireView&, const FireView&) = default;
};

/// imposed_delay: auto (issue 27): the Δt that R_sync's proposals choose, the upper median
/// (the ⌊n/2⌋ + 1-th smallest of n) clamped to `bounds`. The k-th smallest of n lies within the
/// honest proposals' range whenever the liars are fewer than both k and n − k + 1: at the upper
/// median, fewer than half of R_sync (2 of the paper's 6). Any majority is held by the bounds.
/// Of the two medians the upper: an honest robot that saw little of the network errs low. None
/// proposed: the lower bound.
TimestampMs chosen_delay_ms(std::vector<TimestampMs> proposals, const DelayBounds& bounds);

/// The GLBS contract's state: a copyable value. Applying the same calls with the same block
/// stamps to equal contracts gives equal contracts (and equal encodings).
class GlbsContract {
public:
    /// Params come from the genesis, which validates them (r_est ≥ 1); the contract never
    /// fails on odd params, it just follows them.
    explicit GlbsContract(ContractParams params = {});

    /// Applies `call` from `from` in the block `block`. On success returns the events it caused;
    /// on a revert returns why, and the state is unchanged. Never throws.
    [[nodiscard]] Result<std::vector<Event>, CallError> apply(const Address& from, const Call& call,
                                                              const BlockStamp& block);

    const ContractParams& params() const { return m_params; }
    std::size_t fire_count() const { return m_fires.size(); }
    std::optional<FireView> fire(FireId id) const;

    /// The fire a report at `location` would join: the nearest known fire within
    /// params().same_fire_radius_mm (inclusive), the lower id on a tie; nullopt if none.
    std::optional<FireId> fire_near(const Location& location) const;
    /// The fire the swarm acts on: the first that counts (params().witnesses reporters); with one
    /// witness, the first reported.
    std::optional<FireView> counted_fire() const;
    std::optional<Location> location(FireId id) const;

    // Per-fire queries; all false / nullopt for an unknown fire.
    bool async_switched(FireId id) const;
    bool in_r_async(FireId id, const Address& robot) const;
    bool sync_ready(FireId id) const;
    bool is_extinguisher(FireId id, const Address& robot) const;
    std::optional<TimestampMs> trigger_time_ms(FireId id) const;
    bool is_reporter(FireId id, const Address& robot) const;
    /// True also for the reporter (its report is its confirmation).
    bool has_confirmed(FireId id, const Address& robot) const;
    bool has_arrived(FireId id, const Address& robot) const;

    /// The canonical encoding of the whole state (params included), for the state root.
    void encode(Encoder& out) const;

    friend bool operator==(const GlbsContract&, const GlbsContract&) = default;

private:
    struct Fire {
        Location location;
        Address reporter{};
        BlockStamp reported;
        std::vector<Address> reporters;     // distinct, in order; the primary state only with witnesses > 1
        std::vector<Address> confirmations; // stops growing at r_async: then it is R_async
        std::optional<BlockStamp> switched;
        std::vector<Address> arrivals;        // stops growing at r_sync: then it is R_sync
        std::vector<TimestampMs> arrived_ms;  // ready_on: state only, with arrivals
        std::vector<TimestampMs> proposed_ms; // imposed_delay: auto only, with arrivals
        std::optional<BlockStamp> ready;
        friend bool operator==(const Fire&, const Fire&) = default;
    };

    const Fire* find(FireId id) const;
    Result<std::vector<Event>, CallError> report(const Address& from, const Location& location,
                                                 const BlockStamp& block);
    Result<std::vector<Event>, CallError> confirm(const Address& from, FireId id, const BlockStamp& block);
    Result<std::vector<Event>, CallError> arrive(const Address& from, const ConfirmArrival& call,
                                                 const BlockStamp& block);
    bool attested(const Fire& fire, const ConfirmArrival& call, const BlockStamp& block) const;
    void confirm_unchecked(Fire& fire, FireId id, const Address& from, const BlockStamp& block,
                           std::vector<Event>& events);
    std::vector<Address> extinguishers_of(const Fire& fire) const;
    bool corroborated(const Fire& fire) const;
    TimestampMs trigger_of(const Fire& fire) const;
    /// Δt for a ready fire: the genesis's, or under auto the one R_sync chose.
    TimestampMs delay_of(const Fire& fire) const;

    ContractParams m_params;
    std::vector<Fire> m_fires; // index = FireId
};

} // namespace swarm::chain
