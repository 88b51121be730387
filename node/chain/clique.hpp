#pragma once
// Clique (EIP-225, go-ethereum consensus/clique) rules against the parent, and the sealing
// schedule of one sealer. Every sealer is fixed in the genesis: there is no voting.
#include "common/rng.hpp"
#include "node/chain/block.hpp"
#include "node/chain/genesis.hpp"

#include <optional>
#include <span>
#include <string_view>

namespace swarm::chain {

/// geth's wiggleTime: an out-of-turn sealer waits up to (N/2+1) × this, at random.
inline constexpr TimestampMs wiggle_step_ms = 500;
/// A block stamped later than this beyond the local clock is held back, not accepted.
inline constexpr TimestampMs future_tolerance_ms = 500;

inline constexpr std::uint32_t difficulty_in_turn = 2;
inline constexpr std::uint32_t difficulty_out_of_turn = 1;

/// Why a block breaks a Clique rule against its parent.
enum class CliqueError {
    wrong_number,        ///< not parent.number + 1
    timestamp_too_early, ///< EIP-225: timestamp < parent.timestamp + period
    unauthorized_sealer, ///< not in the genesis sealers
    wrong_difficulty,    ///< EIP-225: 2 if in turn (sealers[n mod N]), else 1
    recently_signed,     ///< EIP-225: at most one of floor(N/2)+1 consecutive blocks per sealer
};
std::string_view to_string(CliqueError e);

/// EIP-225 SIGNER_LIMIT: floor(N/2) + 1.
inline std::size_t signer_limit(std::size_t sealers) { return sealers / 2 + 1; }

/// The in-turn sealer of block `number`: sealers[number mod N].
bool in_turn(const Genesis& genesis, BlockNumber number, const Address& sealer);

/// The Clique rules for `header` on `parent`. `recent_sealers` are the sealers of the blocks
/// before it, newest first (parent first); at least signer_limit − 1 of them, or all back to
/// block 1. Block 0 (genesis) has no sealer and is not in the list.
[[nodiscard]] std::optional<CliqueError> validate_clique(const Genesis& genesis, const BlockHeader& header,
                                                         const BlockHeader& parent,
                                                         std::span<const Address> recent_sealers);

/// When one sealer may seal on a head. Geth stamps the block parent.time + period and delays
/// an out-of-turn broadcast by the wiggle; we stamp it with the sim time at which it is sealed,
/// wiggle included. Reason: the GLBS trigger is the ready block's timestamp + Δt and must mean
/// "when its sealer, the first holder, made it" (the paper's t_s2); every Clique rule still holds.
class SealingSchedule {
public:
    SealingSchedule(const Genesis& genesis, const Address& self, Rng rng);

    /// The head changed. `recent_sealers`: the head's sealer and its ancestors', newest first
    /// (as for validate_clique, seen from the next block). Draws this head's wiggle (out of
    /// turn) from the sealer's own generator.
    void on_head(const BlockHeader& head, std::span<const Address> recent_sealers);

    /// The sim time from which this sealer may seal on the current head, or nullopt when it may
    /// not seal on it at all (not a sealer, or it signed too recently).
    std::optional<TimestampMs> seal_time() const { return m_seal_time; }
    bool is_sealer() const { return m_index.has_value(); }

private:
    Genesis m_genesis;
    Address m_self;
    std::optional<std::size_t> m_index;
    Rng m_rng;
    std::optional<TimestampMs> m_seal_time;
};

class ChainState;
class KeyPair;

/// The next block on `parent` (whose state is `parent_state`), stamped `now`: the candidates
/// that apply in order (a transaction whose nonce does not fit is left out), the resulting
/// state root, the Clique difficulty, and the seal of `key`.
Block build_block(const Genesis& genesis, const BlockHeader& parent, const Hash& parent_hash,
                  const ChainState& parent_state, const std::vector<Transaction>& candidates, TimestampMs now,
                  const KeyPair& key);

} // namespace swarm::chain
