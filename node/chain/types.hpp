#pragma once
// The chain's plain value types. Everything that is hashed or signed is encoded canonically
// (encoding.hpp); nothing here is a float, so equal values always give equal bytes.
#include "common/hex.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace swarm::chain {

using Bytes = std::vector<std::uint8_t>;
using Hash = std::array<std::uint8_t, 32>;      ///< SHA-256
using Address = std::array<std::uint8_t, 20>;   ///< first 20 bytes of SHA-256(public key)
using PublicKey = std::array<std::uint8_t, 32>; ///< Ed25519
using Signature = std::array<std::uint8_t, 64>; ///< Ed25519 (deterministic: RFC 8032)
using TimestampMs = std::uint64_t;              ///< milliseconds of simulated time
using BlockNumber = std::uint64_t;
using FireId = std::uint32_t; ///< index of the fire in report order

/// The fire's location in the common frame, in millimetres: fixed point keeps the encoding
/// canonical (a double has several encodings of "the same" value once rounded differently).
struct Location {
    std::int32_t x_mm = 0;
    std::int32_t y_mm = 0;
    friend bool operator==(const Location&, const Location&) = default;
};

// The GLBS contract's calls (node/chain/contract.hpp).
struct ReportFire {
    Location location;
    friend bool operator==(const ReportFire&, const ReportFire&) = default;
};
struct ConfirmFire {
    FireId fire = 0;
    friend bool operator==(const ConfirmFire&, const ConfirmFire&) = default;
};
/// A neighbour's signed word that it saw `subject` at `subject_at` (issue 13's defence against a
/// false arrival): its range-and-bearing reading of the subject, which the attester turns into
/// the common frame with its own pose. The signature (transaction.hpp attestation_payload())
/// covers every other field.
struct Attestation {
    FireId fire = 0;
    Address subject{};
    Address attester{};
    TimestampMs time_ms = 0; ///< the sim time of the reading
    Location subject_at;
    Signature signature{};
    friend bool operator==(const Attestation&, const Attestation&) = default;
};
struct ConfirmArrival {
    FireId fire = 0;
    /// Neighbours' attestations that the caller is at the fire: none in the paper's protocol;
    /// witnesses − 1 of them, from distinct robots, with glbs.witnesses > 1.
    std::vector<Attestation> attestations{};
    /// Under ready_on: state (issue 23): the caller's clock when it arrived, which every fork's
    /// ready block carries alike; the latest of R_sync's is when the wait starts. None in the
    /// paper's protocol.
    std::optional<TimestampMs> at_ms{};
    /// Under glbs.imposed_delay: auto (issue 27): the Δt the caller proposes, from the chain lags
    /// it saw (node/trigger/chain_lag.hpp); R_sync's proposals decide the fire's Δt
    /// (chosen_delay_ms()). None otherwise. Only with at_ms.
    std::optional<TimestampMs> delay_ms{};
    friend bool operator==(const ConfirmArrival&, const ConfirmArrival&) = default;
};
using Call = std::variant<ReportFire, ConfirmFire, ConfirmArrival>;

/// How an extinguisher decides that the S-GLBS is on (issue 14; node/trigger/trigger.hpp).
enum class Trigger : std::uint8_t {
    paper = 0,       ///< the ready block's timestamp + Δt, on the robot's own clock (Section 4.2)
    chain_paced = 1, ///< its head is trigger_blocks blocks past the ready block
    local = 2,       ///< a countdown the robots at the fire agree on over their links
};

/// What an extinguisher waits on through a reorg (issue 23; node/trigger/ready_hold.hpp).
enum class ReadyOn : std::uint8_t {
    block = 0, ///< the head's ready block: a reorg that replaces it starts the wait over (the paper)
    state = 1, ///< the ready decision, whatever block carries it, from the first block that did
};

/// glbs.imposed_delay: auto (issue 27): the range a fire's Δt is clamped to, whatever R_sync
/// proposes. A liar who is less than half of R_sync moves the chosen value only within the
/// honest proposals (chosen_delay_ms()); the bounds hold even against a majority.
struct DelayBounds {
    TimestampMs min_ms = 2'000;
    TimestampMs max_ms = 120'000;
    friend bool operator==(const DelayBounds&, const DelayBounds&) = default;
};

/// The GLBS contract's parameters, fixed in the genesis (node/chain/contract.hpp).
struct ContractParams {
    std::uint32_t r_est = 4;
    std::uint32_t delta_r_sync = 2;
    std::uint32_t delta_r_async = 1;
    std::uint64_t imposed_delay_ms = 10'000; ///< Δt
    /// A report within this distance of a known fire is that fire again (two robots that find
    /// the same fire before either hears of the other's report), and counts as a confirmation.
    std::uint32_t same_fire_radius_mm = 600;
    /// Issue 13's defence against lies that are valid transactions: a fire counts (can be
    /// confirmed, is the one the swarm acts on) only once this many robots reported it, each
    /// from its own sighting; an arrival counts only with witnesses − 1 neighbours' attestations
    /// that the caller is within same_fire_radius_mm of the fire, none older than
    /// attestation_max_age_ms at the block. 1 is the paper's protocol. At 1 it adds nothing to
    /// the genesis or state encodings, so chains of the paper's protocol keep their hashes.
    std::uint32_t witnesses = 1;
    static constexpr TimestampMs attestation_max_age_ms = 5'000;
    /// Like Δt, the trigger changes no block or state, only when robots act on a ready block:
    /// genesis_hash() leaves both out: paired runs share their chain until the first ready head.
    Trigger trigger = Trigger::paper;
    /// chain_paced: k, the blocks past the ready block. Carried only by a chain-paced genesis.
    std::uint32_t trigger_blocks = default_trigger_blocks;
    static constexpr std::uint32_t default_trigger_blocks = 1;
    /// Like the trigger, not consensus: carried by a genesis from format version 4 only when
    /// it is `state`, left out of genesis_hash().
    ReadyOn ready_on = ReadyOn::block;
    /// imposed_delay: auto: R_sync's arrivals propose Δt and imposed_delay_ms is unused. Carried
    /// by a genesis from format version 5 only (with ready_on: state and the paper's trigger),
    /// left out of genesis_hash() like Δt.
    std::optional<DelayBounds> auto_delay{};
    std::uint32_t r_sync() const { return r_est + delta_r_sync; }
    std::uint32_t r_async() const { return r_sync() + delta_r_async; }
    friend bool operator==(const ContractParams&, const ContractParams&) = default;
};

using swarm::to_hex;
/// A short prefix for logs: the first 4 bytes in hex.
template <std::size_t N> std::string short_hex(const std::array<std::uint8_t, N>& a) { return to_hex(a.data(), 4); }

} // namespace swarm::chain
