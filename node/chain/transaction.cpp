#include "node/chain/transaction.hpp"

#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"

#include <variant>

namespace swarm::chain {
namespace {

constexpr std::string_view sign_tag = "swarmswitch/tx/sign";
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
        out.u8(static_cast<std::uint8_t>(CallTag::confirm_arrival));
        out.u32(a->fire);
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
    case static_cast<std::uint8_t>(CallTag::confirm_arrival): tx.call = ConfirmArrival{in.u32()}; break;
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
    // Domain separation: the tag (and its terminating zero) makes a transaction payload differ from
    // every other message a sealer signs (block seals use their own tag).
    for (const char ch : sign_tag)
        out.u8(static_cast<std::uint8_t>(ch));
    out.u8(0);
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

Hash tx_hash(const Transaction& tx) { return tagged_hash(hash_tag, encode(tx)); }

std::string_view to_string(TxError e)
{
    switch (e) {
    case TxError::malformed: return "malformed";
    case TxError::unknown_sender: return "unknown_sender";
    case TxError::bad_signature: return "bad_signature";
    }
    return "unknown";
}

std::optional<TxError> check(const Transaction& tx, const Genesis& genesis)
{
    if (tx.call.valueless_by_exception())
        return TxError::malformed;
    // DESIGN.md "Transactions": only sealers (every robot) may send transactions.
    const auto index = genesis.sealer_index(tx.from);
    if (!index)
        return TxError::unknown_sender;
    if (!verify(genesis.sealers[*index].key, signing_payload(genesis.chain_id, tx), tx.signature))
        return TxError::bad_signature;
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
