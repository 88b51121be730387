#include "node/chain/clique.hpp"

#include "node/chain/chain_state.hpp"
#include "node/chain/keys.hpp"

#include <algorithm>
#include <limits>

namespace swarm::chain {

std::string_view to_string(CliqueError e)
{
    switch (e) {
    case CliqueError::wrong_number: return "wrong_number";
    case CliqueError::timestamp_too_early: return "timestamp_too_early";
    case CliqueError::unauthorized_sealer: return "unauthorized_sealer";
    case CliqueError::wrong_difficulty: return "wrong_difficulty";
    case CliqueError::recently_signed: return "recently_signed";
    }
    return "unknown";
}

bool in_turn(const Genesis& genesis, BlockNumber number, const Address& sealer)
{
    return !genesis.sealers.empty() && genesis.sealers[number % genesis.sealers.size()].address == sealer;
}

namespace {

/// EIP-225: the sealer must not appear among the previous SIGNER_LIMIT − 1 blocks.
bool signed_recently(std::size_t sealers, const Address& sealer, std::span<const Address> recent_sealers)
{
    const std::size_t window = std::min(signer_limit(sealers) - 1, recent_sealers.size());
    return std::find(recent_sealers.begin(), recent_sealers.begin() + static_cast<std::ptrdiff_t>(window), sealer) !=
           recent_sealers.begin() + static_cast<std::ptrdiff_t>(window);
}

} // namespace

std::optional<CliqueError> validate_clique(const Genesis& genesis, const BlockHeader& header, const BlockHeader& parent,
                                           std::span<const Address> recent_sealers)
{
    // Both comparisons without wrapping around (found by test/fuzz/chain_rules): a parent at the
    // last block number has no child, and a parent stamped near the top of the range does not
    // make an early stamp late.
    if (parent.number == std::numeric_limits<BlockNumber>::max() || header.number != parent.number + 1)
        return CliqueError::wrong_number;
    // geth verifyCascadingFields: parent.Time + period > header.Time → errInvalidTimestamp.
    if (header.timestamp < parent.timestamp || header.timestamp - parent.timestamp < genesis.period_ms)
        return CliqueError::timestamp_too_early;
    if (!genesis.sealer_index(header.sealer))
        return CliqueError::unauthorized_sealer;
    const auto expected = in_turn(genesis, header.number, header.sealer) ? difficulty_in_turn : difficulty_out_of_turn;
    if (header.difficulty != expected)
        return CliqueError::wrong_difficulty;
    if (signed_recently(genesis.sealers.size(), header.sealer, recent_sealers))
        return CliqueError::recently_signed;
    return std::nullopt;
}

SealingSchedule::SealingSchedule(const Genesis& genesis, const Address& self, Rng rng)
    : m_genesis(genesis), m_self(self), m_index(genesis.sealer_index(self)), m_rng(rng)
{
}

void SealingSchedule::on_head(const BlockHeader& head, std::span<const Address> recent_sealers)
{
    m_seal_time.reset();
    if (!m_index)
        return;
    if (signed_recently(m_genesis.sealers.size(), m_self, recent_sealers))
        return;
    TimestampMs at = head.timestamp + m_genesis.period_ms;
    if (!in_turn(m_genesis, head.number + 1, m_self)) {
        // geth: wiggle := (len(signers)/2 + 1) × wiggleTime; delay += rand.Int63n(wiggle).
        const auto wiggle = static_cast<std::uint64_t>(signer_limit(m_genesis.sealers.size())) * wiggle_step_ms;
        at += m_rng.below(wiggle);
    }
    m_seal_time = at;
}

Block build_block(const Genesis& genesis, const BlockHeader& parent, const Hash& parent_hash,
                  const ChainState& parent_state, const std::vector<Transaction>& candidates, TimestampMs now,
                  const KeyPair& key)
{
    Block block;
    block.header.parent = parent_hash;
    block.header.number = parent.number + 1;
    block.header.timestamp = now;
    block.header.sealer = key.address();
    block.header.difficulty =
        in_turn(genesis, block.header.number, key.address()) ? difficulty_in_turn : difficulty_out_of_turn;
    ChainState state = parent_state;
    for (const auto& tx : candidates) {
        if (block.transactions.size() >= max_block_transactions)
            break;
        if (state.validate(tx))
            continue;
        state.apply(tx, now, block.header.number);
        block.transactions.push_back(tx);
    }
    block.header.tx_root = tx_root(block.transactions);
    block.header.state_root = state.state_root();
    seal(block, key);
    return block;
}

} // namespace swarm::chain
