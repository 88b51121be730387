#pragma once
// The genesis: what every robot agrees on before the first block (README, "Running swarms": genesis.yaml). The launch
// script writes it once (swarm-keygen); every node loads the same one, and genesis_hash() names it.
#include "node/chain/block.hpp"
#include "node/chain/encoding.hpp"
#include "node/chain/result.hpp"
#include "node/chain/types.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::chain {

/// The format version that encode(const Genesis&) writes first, for the paper's protocol.
inline constexpr std::uint8_t genesis_format_version = 1;
/// The format of a genesis whose contract has witnesses above 1 (issue 13's defence): version 1's
/// fields, then the witnesses. A paper genesis keeps version 1, its bytes and its hash; a version
/// byte rather than an optional last field keeps every encoding prefix-free (test/fuzz/chain_codec
/// found a version-2 genesis cut before its witnesses decoding as a paper genesis).
inline constexpr std::uint8_t genesis_witnesses_version = 2;
/// The format of a genesis whose trigger is not the paper's (issue 14): version 2's fields, then
/// the trigger, then for chain_paced its trigger_blocks.
inline constexpr std::uint8_t genesis_trigger_version = 3;
/// The format of a genesis whose extinguishers wait on the ready state (issue 23): version 3's
/// fields (its trigger may be the paper's), then ready_on.
inline constexpr std::uint8_t genesis_ready_version = 4;
/// The format of a genesis whose Δt R_sync proposes (imposed_delay: auto, issue 27): version 4's
/// fields, then the bounds a chosen Δt is clamped to (min_ms, max_ms).
inline constexpr std::uint8_t genesis_auto_delay_version = 5;
/// At most this many sealers (the config allows at most 1000 robots, every one a sealer).
inline constexpr std::size_t max_sealers = 1024;

/// A robot allowed to seal blocks and send transactions.
struct Sealer {
    Address address{}; ///< address_of(key)
    PublicKey key{};
    friend bool operator==(const Sealer&, const Sealer&) = default;
};

struct Genesis {
    std::uint32_t chain_id = 1;
    std::uint64_t period_ms = 2000; ///< Clique period, ms of sim time
    /// Sorted by address, unique (make_genesis and decode_genesis guarantee it; check() tests it).
    /// EIP-225: the in-turn sealer of block n is sealers[n mod N], so the order is consensus.
    std::vector<Sealer> sealers;
    ContractParams contract;

    /// The position of `address` in `sealers`, or nullopt when it is not a sealer.
    std::optional<std::size_t> sealer_index(const Address& address) const;
    friend bool operator==(const Genesis&, const Genesis&) = default;
};

/// Why a genesis is unusable.
enum class GenesisError {
    no_sealers,          ///< nobody could seal a block
    too_many_sealers,    ///< more than max_sealers
    unsorted_sealers,    ///< not strictly increasing by address (unsorted or a duplicate)
    address_mismatch,    ///< a sealer's address is not address_of(its key)
    zero_period,         ///< period_ms == 0
    zero_r_est,          ///< contract.r_est == 0: a fire nobody needs to put out
    zero_trigger_blocks, ///< contract.trigger_blocks == 0: "past the ready block" needs one block
    /// imposed_delay: auto with another trigger than the paper's or ready_on: block (the proposals
    /// ride on timed arrivals, and only the paper's trigger has a Δt), or min_ms > max_ms
    bad_auto_delay,
};
std::string_view to_string(GenesisError e);

/// The sealers from `keys` (sorted by address, duplicates dropped) and the given parameters.
Genesis make_genesis(std::uint32_t chain_id, std::uint64_t period_ms, std::vector<PublicKey> keys,
                     const ContractParams& contract);

/// nullopt when `genesis` is usable; else the first rule it breaks.
std::optional<GenesisError> check(const Genesis& genesis);

/// Version byte, chain id, period, sealers (count, then address and key each), contract params.
Bytes encode(const Genesis& genesis);
/// The inverse of encode(). A genesis that decodes but fails check() is invalid_value.
Result<Genesis, DecodeError> decode_genesis(const Bytes& data);

/// Tagged hash of encode(genesis): two nodes with the same genesis hash follow the same rules.
Hash genesis_hash(const Genesis& genesis);

/// Block 0: parent = genesis_hash(genesis), timestamp 0, no sealer, difficulty 0, no transactions, the given
/// state root (the chain state's root after loading the genesis), all-zero seal. It is built by
/// every node, never received, so check(const Block&, ...) does not apply to it (difficulty 0).
Block genesis_block(const Genesis& genesis, const Hash& initial_state_root);

} // namespace swarm::chain
