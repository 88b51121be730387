#include "node/chain/chain_state.hpp"

#include "node/chain/encoding.hpp"
#include "node/chain/hash.hpp"

namespace swarm::chain {

namespace {

constexpr std::uint8_t state_encoding_version = 1;

std::optional<NonceError> check_nonce(std::uint64_t expected, std::uint64_t actual)
{
    if (actual < expected)
        return NonceError::nonce_too_low;
    if (actual > expected)
        return NonceError::nonce_gap;
    return std::nullopt;
}

} // namespace

std::string_view to_string(NonceError e)
{
    switch (e) {
    case NonceError::nonce_too_low: return "nonce_too_low";
    case NonceError::nonce_gap: return "nonce_gap";
    }
    return "unknown";
}

ChainState::ChainState(ContractParams params) : m_contract(params) {}

std::uint64_t ChainState::nonce(const Address& from) const
{
    const auto it = m_nonces.find(from);
    return it == m_nonces.end() ? 0 : it->second;
}

std::optional<NonceError> ChainState::validate(const Transaction& tx) const
{
    return check_nonce(nonce(tx.from), tx.nonce);
}

Receipt ChainState::apply(const Transaction& tx, TimestampMs block_time_ms, BlockNumber number)
{
    // Incremented, not set to tx.nonce + 1: a caller that broke the precondition cannot move a
    // nonce backwards and reopen old nonces for replay.
    ++m_nonces[tx.from];
    Receipt receipt{tx.from, tx.nonce, {}, std::nullopt};
    auto outcome = m_contract.apply(tx.from, tx.call, BlockStamp{number, block_time_ms});
    if (outcome)
        receipt.events = std::move(outcome).value();
    else
        receipt.error = outcome.error();
    return receipt;
}

Result<std::vector<Receipt>, TxRejection> ChainState::apply_block(const std::vector<Transaction>& txs,
                                                                  TimestampMs block_time_ms, BlockNumber number)
{
    // First pass: nonces only, tracking the block's own earlier transactions. Calls cannot make
    // a transaction invalid (they revert), so after this pass the second cannot fail and the
    // state is never left half-applied, without copying the contract.
    std::map<Address, std::uint64_t> next;
    for (std::size_t i = 0; i < txs.size(); ++i) {
        const auto& tx = txs[i];
        auto [it, inserted] = next.try_emplace(tx.from, 0);
        if (inserted)
            it->second = nonce(tx.from);
        if (const auto e = check_nonce(it->second, tx.nonce))
            return TxRejection{i, *e};
        ++it->second;
    }
    std::vector<Receipt> receipts;
    receipts.reserve(txs.size());
    for (const auto& tx : txs)
        receipts.push_back(apply(tx, block_time_ms, number));
    return receipts;
}

Bytes ChainState::encode() const
{
    Encoder out;
    out.u8(state_encoding_version);
    out.count(m_nonces.size());
    for (const auto& [address, n] : m_nonces) {
        out.fixed(address);
        out.u64(n);
    }
    m_contract.encode(out);
    return out.take();
}

Hash ChainState::state_root() const { return tagged_hash("swarmswitch/state", encode()); }

} // namespace swarm::chain
