#include "node/chain/transaction.hpp"

#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"

#include <algorithm>
#include <variant>

namespace swarm::chain {
namespace {

constexpr std::string_view sign_tag = "swarmswitch/tx/sign";
constexpr std::string_view attest_tag = "swarmswitch/attest/sign";

void encode_tag(Encoder& out, std::string_view tag)
{
    // Domain separation: the tag (and its terminating zero) makes each signed payload differ from
    // every other message a sealer signs (block seals use their own tag).
    for (const char ch : tag)
        out.u8(static_cast<std::uint8_t>(ch));
    out.u8(0);
}

void encode_unsigned(Encoder& out, const Attestation& a)
{
    out.u32(a.fire);
    out.fixed(a.subject);
    out.fixed(a.attester);
    out.u64(a.time_ms);
    out.i32(a.subject_at.x_mm);
    out.i32(a.subject_at.y_mm);
}

Attestation decode_attestation(Decoder& in)
{
    Attestation a;
    a.fire = in.u32();
    a.subject = in.fixed<20>();
    a.attester = in.fixed<20>();
    a.time_ms = in.u64();
    a.subject_at.x_mm = in.i32();
    a.subject_at.y_mm = in.i32();
    a.signature = in.fixed<64>();
    return a;
}
constexpr std::string_view hash_tag = "swarmswitch/tx";

// Every field but the signature, in wire order (shared by the encoding and the signing payload so
// that the two can never disagree about what a transaction says).
void encode_unsigned(Encoder& out, const Transaction& tx)
{
    out.fixed(tx.from);
    out.u64(tx.nonce);
    // A variant of trivially copyable alternatives is never valueless in practice; if it were,
    // the tag 0xFF is one no decoder accepts (unknown_tag), so the encoding still cannot lie.
    if (const auto* r = std::get_if<ReportFire>(&tx.call)) {
        out.u8(static_cast<std::uint8_t>(CallTag::report_fire));
        out.i32(r->location.x_mm);
        out.i32(r->location.y_mm);
    } else if (const auto* c = std::get_if<ConfirmFire>(&tx.call)) {
        out.u8(static_cast<std::uint8_t>(CallTag::confirm_fire));
        out.u32(c->fire);
    } else if (const auto* a = std::get_if<ConfirmArrival>(&tx.call)) {
        if (a->at_ms) {
            // A proposal rides only on a timed arrival (auto needs ready_on: state): an untimed
            // arrival's encoding has no room for one.
            out.u8(static_cast<std::uint8_t>(a->delay_ms ? CallTag::proposing_arrival : CallTag::timed_arrival));
            out.u32(a->fire);
            out.u64(*a->at_ms);
            if (a->delay_ms)
                out.u64(*a->delay_ms);
            out.count(a->attestations.size());
            for (const auto& att : a->attestations) {
                encode_unsigned(out, att);
                out.fixed(att.signature);
            }
        } else if (a->attestations.empty()) {
            out.u8(static_cast<std::uint8_t>(CallTag::confirm_arrival));
            out.u32(a->fire);
        } else {
            out.u8(static_cast<std::uint8_t>(CallTag::attested_arrival));
            out.u32(a->fire);
            out.count(a->attestations.size());
            for (const auto& att : a->attestations) {
                encode_unsigned(out, att);
                out.fixed(att.signature);
            }
        }
    } else {
        out.u8(0xFF);
    }
}

} // namespace

void encode(Encoder& out, const Transaction& tx)
{
    out.u8(transaction_format_version);
    encode_unsigned(out, tx);
    out.fixed(tx.signature);
}

Bytes encode(const Transaction& tx)
{
    Encoder out;
    encode(out, tx);
    return out.take();
}

Transaction decode_transaction(Decoder& in)
{
    Transaction tx;
    if (in.u8() != transaction_format_version) {
        in.fail(DecodeError::unknown_version); // a truncated input keeps its first error
        return tx;
    }
    tx.from = in.fixed<20>();
    tx.nonce = in.u64();
    const auto tag = in.u8();
    if (!in.ok())
        return tx;
    switch (tag) {
    case static_cast<std::uint8_t>(CallTag::report_fire): {
        ReportFire r;
        r.location.x_mm = in.i32();
        r.location.y_mm = in.i32();
        tx.call = r;
        break;
    }
    case static_cast<std::uint8_t>(CallTag::confirm_fire): tx.call = ConfirmFire{in.u32()}; break;
    case static_cast<std::uint8_t>(CallTag::confirm_arrival): tx.call = ConfirmArrival{in.u32(), {}}; break;
    case static_cast<std::uint8_t>(CallTag::attested_arrival): {
        ConfirmArrival a{in.u32(), {}};
        const auto n = in.count(max_attestations);
        // None is the paper's tag; a second encoding of the same call would give it two hashes.
        if (in.ok() && n == 0) {
            in.fail(DecodeError::invalid_value);
            return tx;
        }
        for (std::size_t i = 0; i < n && in.ok(); ++i)
            a.attestations.push_back(decode_attestation(in));
        tx.call = std::move(a);
        break;
    }
    case static_cast<std::uint8_t>(CallTag::timed_arrival):
    case static_cast<std::uint8_t>(CallTag::proposing_arrival): {
        ConfirmArrival a{in.u32(), {}};
        a.at_ms = in.u64();
        if (tag == static_cast<std::uint8_t>(CallTag::proposing_arrival))
            a.delay_ms = in.u64();
        const auto n = in.count(max_attestations);
        for (std::size_t i = 0; i < n && in.ok(); ++i)
            a.attestations.push_back(decode_attestation(in));
        tx.call = std::move(a);
        break;
    }
    default: in.fail(DecodeError::unknown_tag); return tx;
    }
    tx.signature = in.fixed<64>();
    return tx;
}

Result<Transaction, DecodeError> decode_transaction(const Bytes& data)
{
    Decoder in(data);
    Transaction tx = decode_transaction(in);
    if (const auto e = in.finish())
        return *e;
    return tx;
}

Bytes signing_payload(std::uint32_t chain_id, const Transaction& tx)
{
    Encoder out;
    encode_tag(out, sign_tag);
    out.u8(transaction_format_version);
    out.u32(chain_id);
    encode_unsigned(out, tx);
    return out.take();
}

void sign(Transaction& tx, std::uint32_t chain_id, const KeyPair& key)
{
    tx.from = key.address();
    tx.signature = key.sign(signing_payload(chain_id, tx));
}

Bytes attestation_payload(std::uint32_t chain_id, const Attestation& a)
{
    Encoder out;
    encode_tag(out, attest_tag);
    out.u32(chain_id);
    encode_unsigned(out, a);
    return out.take();
}

void sign(Attestation& a, std::uint32_t chain_id, const KeyPair& key)
{
    a.attester = key.address();
    a.signature = key.sign(attestation_payload(chain_id, a));
}

bool verify(const Attestation& a, const Genesis& genesis)
{
    const auto index = genesis.sealer_index(a.attester);
    return index && verify(genesis.sealers[*index].key, attestation_payload(genesis.chain_id, a), a.signature);
}

Hash tx_hash(const Transaction& tx) { return tagged_hash(hash_tag, encode(tx)); }

std::string_view to_string(TxError e)
{
    switch (e) {
    case TxError::malformed: return "malformed";
    case TxError::unknown_sender: return "unknown_sender";
    case TxError::bad_signature: return "bad_signature";
    case TxError::bad_attestation: return "bad_attestation";
    }
    return "unknown";
}

std::optional<TxError> check(const Transaction& tx, const Genesis& genesis)
{
    if (tx.call.valueless_by_exception())
        return TxError::malformed;
    // Only sealers (every robot) may send transactions.
    const auto index = genesis.sealer_index(tx.from);
    if (!index)
        return TxError::unknown_sender;
    if (!verify(genesis.sealers[*index].key, signing_payload(genesis.chain_id, tx), tx.signature))
        return TxError::bad_signature;
    if (const auto* arrival = std::get_if<ConfirmArrival>(&tx.call)) {
        std::vector<Address> attesters;
        for (const auto& a : arrival->attestations) {
            if (a.fire != arrival->fire || a.subject != tx.from || a.attester == tx.from ||
                std::find(attesters.begin(), attesters.end(), a.attester) != attesters.end() || !verify(a, genesis))
                return TxError::bad_attestation;
            attesters.push_back(a.attester);
        }
    }
    return std::nullopt;
}

Result<Transaction, TxError> decode_and_check_transaction(const Bytes& data, const Genesis& genesis)
{
    auto decoded = decode_transaction(data);
    if (!decoded)
        return TxError::malformed;
    if (const auto e = check(*decoded, genesis))
        return *e;
    return std::move(decoded).value();
}

} // namespace swarm::chain
