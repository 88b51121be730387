#pragma once
// One line of a robot's event log (events/node-K.jsonl) as a typed record (common/record.hpp): a
// step's line, a DDS node's barrier and wire lines, a restarted node's first line, and the final
// line. The node writes them (event_log.cpp, node/dds/adapter_lines.cpp) and the metrics read
// them (run/metrics/run_logs.cpp) through this one description; `swarm-metrics --schema`
// exports it. Field names: event_fields.hpp.
#include "common/record.hpp"
#include "node/robot/event_fields.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarm::robot {

namespace rec = record;
namespace key = fields; // inside a record, `fields` is its member function

/// A head move: {hash, height, reorg}.
struct HeadMoveRecord {
    static constexpr const char* where = "a head move";
    rec::HashHex hash;
    std::uint64_t height = 0;
    bool reorg = false;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::hash, s.hash);
        io.required(key::height, s.height);
        io.required(key::reorg, s.reorg);
    }
    friend bool operator==(const HeadMoveRecord&, const HeadMoveRecord&) = default;
};

/// An own transaction sent: {nonce, call}.
struct SentRecord {
    static constexpr const char* where = "a sent transaction";
    std::uint64_t nonce = 0;
    std::string call;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::nonce, s.nonce);
        io.required(key::call, s.call);
    }
    friend bool operator==(const SentRecord&, const SentRecord&) = default;
};

/// A message refused: {from, reason, detail}.
struct DroppedRecord {
    static constexpr const char* where = "a dropped message";
    std::uint64_t from = 0;
    std::string reason;
    std::string detail;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::from, s.from);
        io.required(key::reason, s.reason);
        io.required(key::detail, s.detail);
    }
    friend bool operator==(const DroppedRecord&, const DroppedRecord&) = default;
};

/// An own transaction included but reverted: {nonce, call, reason}.
struct RevertedRecord {
    static constexpr const char* where = "a reverted transaction";
    std::uint64_t nonce = 0;
    std::string call;
    std::string reason;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::nonce, s.nonce);
        io.required(key::call, s.call);
        io.required(key::reason, s.reason);
    }
    friend bool operator==(const RevertedRecord&, const RevertedRecord&) = default;
};

/// What the network lost of the incoming messages: {lost, cut, overflow}.
struct NetRecord {
    static constexpr const char* where = "the \"net\" object";
    std::uint64_t lost = 0;
    std::uint64_t cut = 0;
    std::uint64_t overflow = 0;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::lost, s.lost);
        io.required(key::cut, s.cut);
        io.required(key::overflow, s.overflow);
    }
    friend bool operator==(const NetRecord&, const NetRecord&) = default;
};

/// The local trigger's countdowns it would not take: {outsider, too_low}.
struct RefusedRecord {
    static constexpr const char* where = "the \"countdown_refused\" object";
    std::uint64_t outsider = 0;
    std::uint64_t too_low = 0;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::outsider, s.outsider);
        io.required(key::too_low, s.too_low);
    }
    friend bool operator==(const RefusedRecord&, const RefusedRecord&) = default;
};

/// Two blocks of one sealer at one height: {sealer, height}.
struct EquivocationRecord {
    static constexpr const char* where = "an equivocation";
    rec::AddressHex sealer;
    std::uint64_t height = 0;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::sealer, s.sealer);
        io.required(key::height, s.height);
    }
    friend bool operator==(const EquivocationRecord&, const EquivocationRecord&) = default;
};

/// A DDS node's messages refused on the wire, by reason: {reason, count}.
struct WireDroppedRecord {
    static constexpr const char* where = "a wire_dropped line";
    std::string reason;
    std::uint64_t count = 0;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::reason, s.reason);
        io.required(key::count, s.count);
    }
    friend bool operator==(const WireDroppedRecord&, const WireDroppedRecord&) = default;
};

/// A restarted node's first line: {reloaded_blocks, height, head}.
struct RestartRecord {
    static constexpr const char* where = "a restart line";
    std::uint64_t reloaded_blocks = 0;
    std::uint64_t height = 0;
    rec::HashHex head;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::reloaded_blocks, s.reloaded_blocks);
        io.required(key::height, s.height);
        io.required(key::head, s.head);
    }
    friend bool operator==(const RestartRecord&, const RestartRecord&) = default;
};

/// The final line's fire: the head's GLBS facts about the fire the robot acts on.
struct FinalFireRecord {
    static constexpr const char* where = "the final line's \"fire\"";
    std::optional<rec::PlaceMm> location; ///< absent in logs older than the key
    rec::OrNull<rec::HashHex> switch_block;
    rec::OrNull<rec::HashHex> ready_block;
    rec::OrNull<std::int64_t> ready_ms;
    rec::OrNull<std::int64_t> trigger_ms;
    std::vector<rec::AddressHex> r_async;
    std::vector<rec::AddressHex> r_sync;
    std::vector<rec::AddressHex> extinguishers;
    /// glbs.ready_on: state only.
    std::optional<rec::OrNull<rec::HashHex>> ready_state;
    std::optional<rec::OrNull<std::int64_t>> state_ms;
    std::optional<std::int64_t> state_delay_ms; ///< glbs.imposed_delay: auto, with a ready state
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.optional(key::location, s.location);
        io.required(key::switch_block, s.switch_block);
        io.required(key::ready_block, s.ready_block);
        io.required(key::ready_ms, s.ready_ms);
        io.required(key::trigger_ms, s.trigger_ms);
        io.required(key::r_async, s.r_async);
        io.required(key::r_sync, s.r_sync);
        io.required(key::extinguishers, s.extinguishers);
        io.optional(key::ready_state, s.ready_state);
        io.optional(key::state_ms, s.state_ms);
        io.optional(key::state_delay_ms, s.state_delay_ms);
    }
    friend bool operator==(const FinalFireRecord&, const FinalFireRecord&) = default;
};

/// The final line: the robot's head when its run ended.
struct FinalRecord {
    static constexpr const char* where = "the final line";
    std::uint64_t height = 0;
    rec::HashHex head;
    std::uint64_t td = 0;
    rec::AddressHex address;
    rec::HashHex genesis; ///< the chain's genesis hash: a log copied in from another run's chain is refused by it
    rec::OrNull<FinalFireRecord> fire;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::height, s.height);
        io.required(key::head, s.head);
        io.required(key::td, s.td);
        io.required(key::address, s.address);
        io.required(key::genesis, s.genesis);
        io.required(key::fire, s.fire);
    }
    friend bool operator==(const FinalRecord&, const FinalRecord&) = default;
};

/// One line of an event log. A step's line has t_ms, in and out and what happened in the step; a
/// DDS node's barrier or wire line, a restart line and the final line have their one key.
struct EventRecord {
    static constexpr const char* where = "an event line";
    std::uint64_t tick = 0;
    std::optional<std::int64_t> t_ms;
    std::optional<std::uint64_t> in;
    std::optional<std::uint64_t> out;
    std::vector<HeadMoveRecord> head;
    std::vector<rec::HashHex> sealed;
    std::vector<SentRecord> tx;
    std::vector<DroppedRecord> dropped;
    std::vector<RevertedRecord> reverted;
    std::optional<NetRecord> net;
    std::vector<std::string> request;
    std::optional<rec::PlaceMm> report_at;
    std::vector<std::string> glbs;
    std::vector<std::string> glbs_lost;
    std::optional<rec::OrNull<rec::HashHex>> switch_block;
    std::optional<rec::OrNull<rec::HashHex>> ready_block;
    std::optional<std::int64_t> ready_ms;
    std::optional<std::int64_t> trigger_ms;
    std::optional<rec::OrNull<rec::HashHex>> ready_state;
    std::optional<std::int64_t> state_ms;
    std::optional<std::int64_t> state_block_ms;
    std::optional<std::int64_t> state_delay_ms;
    std::optional<std::int64_t> delay_proposal_ms;
    std::optional<std::string> behaviour;
    std::optional<std::string> water; ///< "on" or "off"
    std::optional<RefusedRecord> countdown_refused;
    rec::Counts byzantine; ///< a Byzantine robot's deeds, by name
    std::vector<EquivocationRecord> equivocation;
    rec::Counts pool_refused; ///< transactions the pool refused, by reason
    std::vector<rec::RobotNumber> barrier_gave_up_on;
    std::optional<WireDroppedRecord> wire_dropped;
    std::optional<RestartRecord> restart;
    std::optional<FinalRecord> final;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        io.required(key::tick, s.tick);
        io.optional(key::t_ms, s.t_ms);
        io.optional(key::in, s.in);
        io.optional(key::out, s.out);
        io.listed(key::head, s.head);
        io.listed(key::sealed, s.sealed);
        io.listed(key::tx, s.tx);
        io.listed(key::dropped, s.dropped);
        io.listed(key::reverted, s.reverted);
        io.optional(key::net, s.net);
        io.listed(key::request, s.request);
        io.optional(key::report_at, s.report_at);
        io.listed(key::glbs, s.glbs);
        io.listed(key::glbs_lost, s.glbs_lost);
        io.optional(key::switch_block, s.switch_block);
        io.optional(key::ready_block, s.ready_block);
        io.optional(key::ready_ms, s.ready_ms);
        io.optional(key::trigger_ms, s.trigger_ms);
        io.optional(key::ready_state, s.ready_state);
        io.optional(key::state_ms, s.state_ms);
        io.optional(key::state_block_ms, s.state_block_ms);
        io.optional(key::state_delay_ms, s.state_delay_ms);
        io.optional(key::delay_proposal_ms, s.delay_proposal_ms);
        io.optional(key::behaviour, s.behaviour);
        io.optional(key::water, s.water);
        io.optional(key::countdown_refused, s.countdown_refused);
        io.listed(key::byzantine, s.byzantine);
        io.listed(key::equivocation, s.equivocation);
        io.listed(key::pool_refused, s.pool_refused);
        io.listed(key::barrier_gave_up_on, s.barrier_gave_up_on);
        io.optional(key::wire_dropped, s.wire_dropped);
        io.optional(key::restart, s.restart);
        io.optional(key::final_head, s.final);
    }
    friend bool operator==(const EventRecord&, const EventRecord&) = default;
};

} // namespace swarm::robot
