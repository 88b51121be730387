#pragma once
// The state after a chain of blocks: every sender's nonce and the GLBS contract. A copyable
// value, so a node can keep one per block it may build on (forks, reorgs).
//
// Checked here: nonces only. Signatures, known senders and well-formed calls are the
// transaction and block checks' business; by the time a transaction reaches this state it is
// trusted to be from `from`.
#include "node/chain/contract.hpp"
#include "node/chain/result.hpp"
#include "node/chain/transaction.hpp"
#include "node/chain/types.hpp"

#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace swarm::chain {

/// Why a transaction cannot be applied to this state. Consensus-level: a block that carries
/// such a transaction is invalid (unlike a CallError, which is a valid, reverted call).
enum class NonceError {
    nonce_too_low, ///< already used (a replay, or the same transaction twice)
    nonce_gap,     ///< from the future: an earlier nonce of the sender is missing
};
std::string_view to_string(NonceError e);

/// What applying one transaction did. Exactly one of: `error` set (a revert: no events, the
/// contract unchanged) or `error` empty and `events` the call's events (possibly empty).
struct Receipt {
    Address from{};
    std::uint64_t nonce = 0;
    std::vector<Event> events;
    std::optional<CallError> error;
    bool ok() const { return !error; }
    friend bool operator==(const Receipt&, const Receipt&) = default;
};

/// The first transaction of a block that failed validation.
struct TxRejection {
    std::size_t index = 0; ///< in the block's transaction list
    NonceError error = NonceError::nonce_too_low;
    friend bool operator==(const TxRejection&, const TxRejection&) = default;
};

class ChainState {
public:
    explicit ChainState(ContractParams params = {});

    /// The nonce `from`'s next transaction must carry: the number of its transactions applied
    /// so far (0 if never seen).
    std::uint64_t nonce(const Address& from) const;

    /// nullopt if tx.nonce is exactly nonce(tx.from).
    [[nodiscard]] std::optional<NonceError> validate(const Transaction& tx) const;

    /// Applies a transaction in block `number` with timestamp `block_time_ms`. Precondition:
    /// validate(tx) passed (not re-checked). Always consumes the nonce, also when the call
    /// reverts: as in Ethereum a valid transaction whose call fails is still included, so a
    /// block stays valid when two robots race for the same slot (say, the last place in R_async).
    Receipt apply(const Transaction& tx, TimestampMs block_time_ms, BlockNumber number);

    /// Validates and applies a block's transactions in order (a sender may have several, with
    /// consecutive nonces). All or nothing: if any fails validation the state is unchanged and
    /// the first failure is returned.
    [[nodiscard]] Result<std::vector<Receipt>, TxRejection> apply_block(const std::vector<Transaction>& txs,
                                                                        TimestampMs block_time_ms, BlockNumber number);

    const GlbsContract& contract() const { return m_contract; }

    /// tagged_hash("swarmswitch/state", encoding): equal histories give equal roots, any state
    /// difference (a nonce, a confirmation's order, a block stamp) a different one.
    Hash state_root() const;
    /// The canonical encoding the root is computed over: version, nonces sorted by address,
    /// then the contract.
    Bytes encode() const;

    friend bool operator==(const ChainState&, const ChainState&) = default;

private:
    std::map<Address, std::uint64_t> m_nonces; // sorted: the encoding iterates it in order
    GlbsContract m_contract;
};

} // namespace swarm::chain
