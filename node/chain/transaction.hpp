#pragma once
#include "node/chain/encoding.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/result.hpp"
#include "node/chain/types.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace swarm::chain {

struct Genesis;

/// A signed call to the GLBS contract. The signature covers (chain id, from, nonce, call).
struct Transaction {
    Address from{};
    std::uint64_t nonce = 0; ///< the sender's n-th transaction, from 0
    Call call;
    Signature signature{};
    friend bool operator==(const Transaction&, const Transaction&) = default;
};

/// The format version that encode(const Transaction&) writes first.
inline constexpr std::uint8_t transaction_format_version = 1;

/// The call tags on the wire: the index of the alternative in Call.
/// An arrival with attestations has a tag of its own, so that one without keeps the paper's bytes.
/// A timed arrival (ready_on: state) has one too, with its attestations, if any, after the time.
enum class CallTag : std::uint8_t {
    report_fire = 0,
    confirm_fire = 1,
    confirm_arrival = 2,
    attested_arrival = 3,
    timed_arrival = 4,
    proposing_arrival = 5, ///< timed, with a proposed Δt (imposed_delay: auto)
};

/// At most this many attestations in one arrival (glbs.witnesses − 1 are needed).
inline constexpr std::size_t max_attestations = 8;

/// Version byte, from, nonce, call (tag byte, then its fields), signature.
Bytes encode(const Transaction& tx);
/// Appends encode(tx) to `out` (blocks embed transactions this way).
void encode(Encoder& out, const Transaction& tx);
/// Reads one transaction from `in`; on error `in` holds the reason and the result is unspecified.
Transaction decode_transaction(Decoder& in);
/// The inverse of encode(); the whole input must be one transaction.
Result<Transaction, DecodeError> decode_transaction(const Bytes& data);

/// What the sender signs: a domain tag, the chain id and every field but the signature. The chain
/// id keeps a transaction of one swarm from being replayed on another with the same keys.
Bytes signing_payload(std::uint32_t chain_id, const Transaction& tx);

/// Sets tx.from to the key's address and tx.signature to its signature of signing_payload().
void sign(Transaction& tx, std::uint32_t chain_id, const KeyPair& key);

/// What an attester signs: a domain tag, the chain id and every field of `a` but the signature.
Bytes attestation_payload(std::uint32_t chain_id, const Attestation& a);
/// Sets a.attester to the key's address and a.signature to its signature of attestation_payload().
void sign(Attestation& a, std::uint32_t chain_id, const KeyPair& key);
/// Whether `a` is signed by its attester, a sealer of the genesis.
bool verify(const Attestation& a, const Genesis& genesis);

/// Tagged hash of the full encoding, signature included. Ed25519 signatures are not malleable
/// (OpenSSL rejects S >= L, RFC 8032 §5.1.7), so a valid transaction has exactly one hash.
Hash tx_hash(const Transaction& tx);

/// Why a transaction is invalid on its own, without the chain state.
enum class TxError {
    malformed,      ///< the bytes do not decode, or the call holds no value
    unknown_sender, ///< `from` is not a sealer of the genesis
    bad_signature,  ///< the signature does not verify with the sender's key
    /// an arrival's attestation is not about this sender and fire, is the sender's own, repeats
    /// an attester, or is not signed by its attester, a sealer of the genesis
    bad_attestation,
};
std::string_view to_string(TxError e);

/// Context-free check (Bitcoin Core's CheckTransaction): nullopt when the sender is a genesis
/// sealer, the signature is that sealer's over signing_payload(genesis.chain_id, tx), and an
/// arrival's attestations are about this sender and fire, each signed by another sealer. Nonces
/// and the contract's rules (how many attestations, where, how old) need the chain state and are
/// checked elsewhere.
[[nodiscard]] std::optional<TxError> check(const Transaction& tx, const Genesis& genesis);

/// Decodes and checks a transaction received from a peer; a decoding failure is `malformed`.
[[nodiscard]] Result<Transaction, TxError> decode_and_check_transaction(const Bytes& data, const Genesis& genesis);

} // namespace swarm::chain
