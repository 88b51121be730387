// Fuzz target: the chain's canonical decoders (node/chain/encoding, transaction, block, genesis).
// Every input goes to every decoder. Invariants:
// - a decoder that accepts its input gives a value whose encoding is exactly the input (the
//   format is canonical: one value, one encoding), and refuses every strict prefix of it as
//   truncated (no optional fields);
// - a decoder that refuses says why with a named DecodeError; decode_and_check_* map it as
//   documented (oversized stays oversized, anything else is malformed);
// - a decoded genesis passes check(), a decoded block or transaction that decode_and_check_*
//   accepts passes check() again;
// - Decoder: a program of reads taken from the input itself reads exactly what a reference
//   big-endian reader reads, never moves backwards, and after its first error reads zeros and
//   keeps that error.
#include "fuzz_check.hpp"

#include "node/chain/block.hpp"
#include "node/chain/encoding.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::fuzz {
namespace {

using namespace swarm::chain;

// The unit tests' genesis (test/unit/chain/fixture.hpp): five robots of seed 42, chain 7.
const Genesis& fixture_genesis()
{
    static const Genesis g = [] {
        std::vector<PublicKey> keys;
        for (std::uint32_t i = 0; i < 5; ++i)
            keys.push_back(derive_robot_key(42, i).value().public_key());
        return make_genesis(7, 2000, keys, ContractParams{});
    }();
    return g;
}

bool named(DecodeError e) { return to_string(e) != "unknown"; }

Bytes prefix(const Bytes& b, std::size_t n) { return Bytes(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n)); }

// The prefixes worth trying: every one of a short input, a spread of a long one.
std::vector<std::size_t> prefix_lengths(std::size_t size)
{
    std::vector<std::size_t> out;
    if (size <= 200) {
        for (std::size_t n = 0; n < size; ++n)
            out.push_back(n);
        return out;
    }
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, size / 4, size / 2, size - 65, size - 64, size - 1})
        out.push_back(n);
    return out;
}

template <class Decode> void refuses_prefixes_as_truncated(const Bytes& input, Decode decode, std::string_view what)
{
    for (const std::size_t n : prefix_lengths(input.size())) {
        const auto r = decode(prefix(input, n));
        require(!r.ok() && r.error() == DecodeError::truncated, what);
    }
}

void transaction(const Bytes& input)
{
    const auto r = decode_transaction(input);
    const auto checked = decode_and_check_transaction(input, fixture_genesis());
    if (!r) {
        require(named(r.error()), "a refused transaction names a DecodeError");
        require(!checked && checked.error() == TxError::malformed, "undecodable transaction is malformed");
        return;
    }
    require(encode(*r) == input, "transaction: encode(decode(b)) == b");
    refuses_prefixes_as_truncated(
        input, [](const Bytes& b) { return decode_transaction(b); }, "transaction: a strict prefix is truncated");
    if (checked) {
        require(*checked == *r, "decode_and_check_transaction decodes as decode_transaction");
        require(!check(*checked, fixture_genesis()), "an accepted transaction passes check() again");
    } else {
        require(checked.error() != TxError::malformed, "a decodable transaction is not malformed");
        require(check(*r, fixture_genesis()) == checked.error(), "decode_and_check gives check()'s reason");
    }
}

void header(const Bytes& input)
{
    const auto r = decode_header(input);
    if (!r) {
        require(named(r.error()), "a refused header names a DecodeError");
        return;
    }
    require(encode(*r) == input, "header: encode(decode(b)) == b");
    refuses_prefixes_as_truncated(
        input, [](const Bytes& b) { return decode_header(b); }, "header: a strict prefix is truncated");
}

void block(const Bytes& input)
{
    const auto r = decode_block(input);
    const auto checked = decode_and_check_block(input, fixture_genesis());
    if (!r) {
        require(named(r.error()), "a refused block names a DecodeError");
        require(input.size() <= max_block_size || r.error() == DecodeError::oversized,
                "a block above max_block_size is oversized");
        const BlockError expected = r.error() == DecodeError::oversized ? BlockError::oversized : BlockError::malformed;
        require(!checked && checked.error() == expected, "undecodable block: oversized or malformed");
        return;
    }
    require(r->transactions.size() <= max_block_transactions, "a decoded block is within max_block_transactions");
    require(encode(*r) == input, "block: encode(decode(b)) == b");
    refuses_prefixes_as_truncated(
        input, [](const Bytes& b) { return decode_block(b); }, "block: a strict prefix is truncated");
    if (checked) {
        require(*checked == *r, "decode_and_check_block decodes as decode_block");
        require(!check(*checked, fixture_genesis()), "an accepted block passes check() again");
    } else {
        require(check(*r, fixture_genesis()) == checked.error(), "decode_and_check gives check()'s reason");
    }
}

void genesis(const Bytes& input)
{
    const auto r = decode_genesis(input);
    if (!r) {
        require(named(r.error()), "a refused genesis names a DecodeError");
        return;
    }
    require(!check(*r), "a decoded genesis passes check()");
    require(encode(*r) == input, "genesis: encode(decode(b)) == b");
    refuses_prefixes_as_truncated(
        input, [](const Bytes& b) { return decode_genesis(b); }, "genesis: a strict prefix is truncated");
}

// A reference reader of big-endian integers over the same bytes.
struct Reference {
    const Bytes& data;
    std::size_t pos = 0;
    bool failed = false;

    std::optional<std::uint64_t> read(std::size_t n)
    {
        if (failed || n > data.size() - pos) {
            failed = true;
            return std::nullopt;
        }
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < n && i < 8; ++i)
            v = (v << 8) | data[pos + i];
        pos += n;
        return v;
    }
};

// Runs the decoder on the input with a program of reads taken from the input's own bytes (the
// program byte is read by the decoder too), beside the reference reader.
void decoder(const Bytes& input)
{
    Decoder d(input);
    Reference ref{input};
    std::size_t remaining = d.remaining();
    while (d.ok() && d.remaining() > 0) {
        const std::uint8_t op = d.u8();
        require(ref.read(1) == op, "Decoder::u8 reads the next byte");
        switch (op % 8) {
        case 0: require(ref.read(1).value_or(0) == d.u8(), "Decoder::u8"); break;
        case 1: require(ref.read(4).value_or(0) == d.u32(), "Decoder::u32 is big-endian"); break;
        case 2: require(ref.read(8).value_or(0) == d.u64(), "Decoder::u64 is big-endian"); break;
        case 3: {
            const auto expected = ref.read(1);
            const bool b = d.boolean();
            require(b == (expected == 1), "Decoder::boolean is byte 1");
            if (expected && *expected > 1) {
                require(d.error() == DecodeError::invalid_value, "a bool byte above 1 is invalid_value");
                ref.failed = true;
            }
            break;
        }
        case 4: {
            const std::size_t max = op / 8; // 0..31
            const auto n = ref.read(4);
            const Bytes got = d.bytes(max);
            if (n && *n > max) {
                require(d.error() == DecodeError::oversized && got.empty(), "Decoder::bytes above max is oversized");
                ref.failed = true;
            } else if (n) {
                const std::size_t start = ref.pos;
                if (ref.read(*n)) {
                    require(got == Bytes(input.begin() + static_cast<std::ptrdiff_t>(start),
                                         input.begin() + static_cast<std::ptrdiff_t>(start + *n)),
                            "Decoder::bytes reads its length, then that many bytes");
                } else {
                    require(got.empty() && d.error() == DecodeError::truncated, "short Decoder::bytes is truncated");
                }
            } else {
                require(got.empty(), "a failed Decoder::bytes is empty");
            }
            break;
        }
        case 5: {
            const std::size_t max = op / 8;
            const auto n = ref.read(4);
            const std::size_t got = d.count(max);
            if (n && *n > max) {
                require(d.error() == DecodeError::oversized && got == 0, "Decoder::count above max is oversized");
                ref.failed = true;
            } else {
                require(got == n.value_or(0), "Decoder::count reads a u32");
            }
            break;
        }
        case 6: {
            const auto a = d.fixed<20>();
            const std::size_t start = ref.pos;
            if (ref.read(20))
                require(std::equal(a.begin(), a.end(), input.begin() + static_cast<std::ptrdiff_t>(start)),
                        "Decoder::fixed reads the next N bytes");
            else
                require(std::all_of(a.begin(), a.end(), [](std::uint8_t x) { return x == 0; }),
                        "a failed Decoder::fixed gives zeros");
            break;
        }
        default:
            d.fail(DecodeError::unknown_tag);
            ref.failed = true;
            break;
        }
        require(d.ok() == !ref.failed, "Decoder fails exactly when the reference does");
        require(d.remaining() <= remaining, "Decoder never moves backwards");
        remaining = d.remaining();
    }
    const auto first = d.error();
    // After an error: zeros, the same error, the same position.
    if (first) {
        require(d.u8() == 0 && d.u32() == 0 && d.u64() == 0 && d.bytes(8).empty() && d.count(8) == 0,
                "reads after an error give zeros");
        require(d.error() == first && d.finish() == first, "the first error wins");
        require(d.remaining() == remaining, "reads after an error consume nothing");
    } else {
        require(d.finish() == std::nullopt, "a decoder that read everything finishes cleanly");
    }
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm::fuzz;
    const swarm::chain::Bytes input(data, data + size);
    transaction(input);
    header(input);
    block(input);
    genesis(input);
    decoder(input);
    return 0;
}
