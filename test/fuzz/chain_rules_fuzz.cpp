// Fuzz target: the chain's validators (node/chain/transaction, block, genesis, clique) on values
// built from the input, so that the accepting paths are reached (random bytes almost never carry
// a valid signature). The target builds a transaction, a block, a genesis or a Clique header on
// a parent, signs or seals it with a genesis key (or not), changes some of it afterwards, and
// knows from what it did what the validator must say. Invariants:
// - check(tx) and check(block) give exactly the reason a reference written here from the
//   headers' rules gives (in check()'s order), also after encode → decode_and_check_*;
// - check(genesis) agrees with a reference of its rules, and a usable genesis round-trips;
// - validate_clique agrees with a reference of EIP-225's rules computed without overflow;
// - SealingSchedule: when it says a sealer may seal on a head at time t, the header it would
//   seal there passes validate_clique, and when it says it may not, the sealer is not a genesis
//   sealer or signed too recently.
#include "fuzz_check.hpp"

#include "common/rng.hpp"
#include "node/chain/block.hpp"
#include "node/chain/clique.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarm::fuzz {
namespace {

using namespace swarm::chain;

constexpr std::size_t genesis_robots = 5; // the unit tests' fixture: keys 0..4 of seed 42, chain 7
constexpr std::uint32_t genesis_chain_id = 7;

/// Keys 0..7 of seed 42 (0..4 are the genesis sealers), then an outsider (seed 43).
const std::vector<KeyPair>& keys()
{
    static const std::vector<KeyPair> k = [] {
        std::vector<KeyPair> out;
        for (std::uint32_t i = 0; i < 8; ++i)
            out.push_back(derive_robot_key(42, i).value());
        out.push_back(derive_robot_key(43, 0).value());
        return out;
    }();
    return k;
}

Genesis genesis_of(std::uint32_t chain_id, std::uint64_t period_ms, std::size_t first, std::size_t count)
{
    std::vector<PublicKey> pub;
    for (std::size_t i = first; i < first + count; ++i)
        pub.push_back(keys()[i].public_key());
    return make_genesis(chain_id, period_ms, pub, ContractParams{});
}

const Genesis& fixture_genesis()
{
    static const Genesis g = genesis_of(genesis_chain_id, 2000, 0, genesis_robots);
    return g;
}

/// The reference's sealer lookup: a linear search, not sealer_index()'s binary search.
std::optional<std::size_t> find_sealer(const Genesis& g, const Address& a)
{
    for (std::size_t i = 0; i < g.sealers.size(); ++i)
        if (g.sealers[i].address == a)
            return i;
    return std::nullopt;
}

template <std::size_t N> void flip_one_bit(FuzzedDataProvider& in, std::array<std::uint8_t, N>& a)
{
    const auto bit = in.ConsumeIntegralInRange<std::size_t>(0, 8 * N - 1);
    a[bit / 8] = static_cast<std::uint8_t>(a[bit / 8] ^ (1u << (bit % 8)));
}

template <std::size_t N> std::array<std::uint8_t, N> some_bytes(FuzzedDataProvider& in)
{
    std::array<std::uint8_t, N> a{};
    const auto b = in.ConsumeBytes<std::uint8_t>(N);
    std::copy(b.begin(), b.end(), a.begin());
    return a;
}

Call some_call(FuzzedDataProvider& in)
{
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: return ReportFire{Location{in.ConsumeIntegral<std::int32_t>(), in.ConsumeIntegral<std::int32_t>()}};
    case 1: return ConfirmFire{in.ConsumeIntegral<FireId>()};
    default: return ConfirmArrival{in.ConsumeIntegral<FireId>()};
    }
}

struct MadeTx {
    Transaction tx;
    std::optional<TxError> expected;
};

// A transaction signed by one of keys() (genesis sealer or not), for the right chain or another,
// then perhaps changed; `expected` is what check() must say about it.
MadeTx make_tx(FuzzedDataProvider& in, const Genesis& g)
{
    MadeTx m;
    m.tx.nonce = in.ConsumeIntegral<std::uint64_t>();
    m.tx.call = some_call(in);
    const auto signer = in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1);
    const std::uint32_t chain_id = in.ConsumeBool() ? g.chain_id : in.ConsumeIntegral<std::uint32_t>();
    sign(m.tx, chain_id, keys()[signer]);
    const Transaction as_signed = m.tx;
    bool signature_touched = false;
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 1: flip_one_bit(in, m.tx.signature), signature_touched = true; break;
    case 2: m.tx.from = keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)].address(); break;
    case 3: m.tx.from = some_bytes<20>(in); break;
    case 4: m.tx.nonce ^= in.ConsumeIntegral<std::uint64_t>(); break;
    case 5: m.tx.call = some_call(in); break;
    default: break;
    }
    // Ed25519 is strongly unforgeable: the signature verifies exactly when nothing it covers (or
    // it) changed and it was made for this chain by the key of `from`.
    const bool intact = !signature_touched && m.tx.from == as_signed.from && m.tx.nonce == as_signed.nonce &&
                        m.tx.call == as_signed.call && chain_id == g.chain_id;
    if (!find_sealer(g, m.tx.from))
        m.expected = TxError::unknown_sender;
    else if (!intact)
        m.expected = TxError::bad_signature;
    return m;
}

void transaction(FuzzedDataProvider& in)
{
    const MadeTx m = make_tx(in, fixture_genesis());
    require(check(m.tx, fixture_genesis()) == m.expected, "check(tx) gives the reference's reason");
    const Bytes wire = encode(m.tx);
    const auto decoded = decode_and_check_transaction(wire, fixture_genesis());
    if (m.expected)
        require(!decoded && decoded.error() == *m.expected, "decode_and_check_transaction: the same reason");
    else
        require(decoded && *decoded == m.tx, "decode_and_check_transaction accepts what check() accepts");
}

void block(FuzzedDataProvider& in)
{
    const Genesis& g = fixture_genesis();
    Block b;
    b.header.parent = some_bytes<32>(in);
    b.header.number = in.ConsumeIntegral<BlockNumber>();
    b.header.timestamp = in.ConsumeIntegral<TimestampMs>();
    b.header.difficulty =
        in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint32_t>(1, 2) : in.ConsumeIntegral<std::uint32_t>();
    b.header.state_root = some_bytes<32>(in);
    std::optional<BlockError> bad_tx;
    const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 4);
    for (std::size_t i = 0; i < n; ++i) {
        const MadeTx m = make_tx(in, g);
        if (m.expected)
            bad_tx = BlockError::bad_transaction;
        b.transactions.push_back(m.tx);
    }
    b.header.tx_root = tx_root(b.transactions);
    const auto sealer = in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1);
    seal(b, keys()[sealer]);
    const Block as_sealed = b;
    bool root_touched = false;
    bool seal_touched = false;
    switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 1: flip_one_bit(in, b.seal), seal_touched = true; break;
    case 2: flip_one_bit(in, b.header.tx_root), root_touched = true; break;
    case 3: b.header.sealer = keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)].address(); break;
    case 4: b.header.timestamp ^= in.ConsumeIntegral<TimestampMs>(); break;
    case 5: b.header.number ^= in.ConsumeIntegral<BlockNumber>(); break;
    case 6: flip_one_bit(in, b.header.state_root); break;
    case 7:
        if (!b.transactions.empty()) {
            // A transaction swapped for another after sealing: the root no longer matches.
            b.transactions.back() = make_tx(in, g).tx;
            root_touched = b.transactions.back() != as_sealed.transactions.back();
        }
        break;
    default: break;
    }
    // check()'s order: size, difficulty, sealer, tx root, seal, transactions.
    std::optional<BlockError> expected;
    if (b.header.difficulty != 1 && b.header.difficulty != 2)
        expected = BlockError::bad_difficulty;
    else if (!find_sealer(g, b.header.sealer))
        expected = BlockError::unknown_sealer;
    else if (root_touched)
        expected = BlockError::bad_tx_root;
    else if (seal_touched || b.header != as_sealed.header)
        expected = BlockError::bad_seal;
    else if (bad_tx || b.transactions != as_sealed.transactions)
        expected = BlockError::bad_transaction;
    require(check(b, g) == expected, "check(block) gives the reference's reason");

    const Bytes wire = encode(b);
    const auto decoded = decode_block(wire);
    require(decoded && *decoded == b, "decode_block(encode(block)) == block");
    const auto checked = decode_and_check_block(wire, g);
    if (expected)
        require(!checked && checked.error() == *expected, "decode_and_check_block: the same reason");
    else
        require(checked && *checked == b, "decode_and_check_block accepts what check() accepts");
}

void genesis(FuzzedDataProvider& in)
{
    Genesis g;
    g.chain_id = in.ConsumeIntegral<std::uint32_t>();
    g.period_ms =
        in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint64_t>(0, 3) : in.ConsumeIntegral<std::uint64_t>();
    g.contract.r_est = in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
    g.contract.delta_r_sync = in.ConsumeIntegral<std::uint32_t>();
    g.contract.delta_r_async = in.ConsumeIntegral<std::uint32_t>();
    g.contract.imposed_delay_ms = in.ConsumeIntegral<std::uint64_t>();
    g.contract.same_fire_radius_mm = in.ConsumeIntegral<std::uint32_t>();
    const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 10);
    for (std::size_t i = 0; i < n; ++i) {
        Sealer s;
        s.key = keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)].public_key();
        s.address = in.ConsumeBool() ? address_of(s.key) : some_bytes<20>(in);
        g.sealers.push_back(s);
    }
    if (in.ConsumeBool())
        std::sort(g.sealers.begin(), g.sealers.end(),
                  [](const Sealer& a, const Sealer& b) { return a.address < b.address; });

    std::optional<GenesisError> expected;
    if (g.sealers.empty())
        expected = GenesisError::no_sealers;
    for (std::size_t i = 0; i < g.sealers.size() && !expected; ++i) {
        if (g.sealers[i].address != address_of(g.sealers[i].key))
            expected = GenesisError::address_mismatch;
        else if (i > 0 && !(g.sealers[i - 1].address < g.sealers[i].address))
            expected = GenesisError::unsorted_sealers;
    }
    if (!expected && g.period_ms == 0)
        expected = GenesisError::zero_period;
    if (!expected && g.contract.r_est == 0)
        expected = GenesisError::zero_r_est;
    require(check(g) == expected, "check(genesis) gives the reference's reason");

    const auto decoded = decode_genesis(encode(g));
    if (expected)
        require(!decoded && decoded.error() == DecodeError::invalid_value, "an unusable genesis decodes as invalid");
    else
        require(decoded && *decoded == g, "decode_genesis(encode(genesis)) == genesis");
    // make_genesis sorts and dedups; its result is usable whenever it has a sealer and the rest is.
    std::vector<PublicKey> pub;
    for (const auto& s : g.sealers)
        pub.push_back(s.key);
    const Genesis made = make_genesis(g.chain_id, g.period_ms, pub, g.contract);
    const bool params_ok = g.period_ms != 0 && g.contract.r_est != 0;
    require(check(made).has_value() == (pub.empty() || !params_ok), "make_genesis gives a usable genesis");
    for (const auto& s : g.sealers)
        require(made.sealer_index(address_of(s.key)) == find_sealer(made, address_of(s.key)) &&
                    made.sealer_index(address_of(s.key)).has_value(),
                "every key given to make_genesis is a sealer, found by sealer_index");
}

// A header on a parent, in a genesis of 1..8 sealers; numbers and stamps near the parent's (or
// anywhere), sealer and difficulty right or not, and the recent sealers before it.
struct CliqueCase {
    Genesis genesis;
    BlockHeader parent, header;
    std::vector<Address> recent;
};

CliqueCase clique_case(FuzzedDataProvider& in)
{
    CliqueCase c;
    const auto count = in.ConsumeIntegralInRange<std::size_t>(1, 8);
    const auto period =
        in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint64_t>(0, 5000) : in.ConsumeIntegral<std::uint64_t>();
    c.genesis = genesis_of(1, period, 0, count);
    c.parent.number = in.ConsumeIntegral<BlockNumber>();
    c.parent.timestamp = in.ConsumeIntegral<TimestampMs>();
    c.parent.sealer = c.genesis.sealers[in.ConsumeIntegralInRange<std::size_t>(0, count - 1)].address;
    c.header.parent = some_bytes<32>(in);
    c.header.number = in.ConsumeBool() ? c.parent.number + in.ConsumeIntegralInRange<BlockNumber>(0, 2)
                                       : in.ConsumeIntegral<BlockNumber>();
    c.header.timestamp = in.ConsumeBool() ? c.parent.timestamp + in.ConsumeIntegralInRange<TimestampMs>(0, 2 * period)
                                          : in.ConsumeIntegral<TimestampMs>();
    const auto who = in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1);
    c.header.sealer = keys()[who].address();
    c.header.difficulty = in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
    const auto recent = in.ConsumeIntegralInRange<std::size_t>(0, 8);
    for (std::size_t i = 0; i < recent; ++i)
        c.recent.push_back(keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)].address());
    return c;
}

// EIP-225 as its text says it, in unbounded arithmetic.
std::optional<CliqueError> reference_clique(const CliqueCase& c)
{
    using Wide = unsigned __int128;
    const Genesis& g = c.genesis;
    if (Wide{c.header.number} != Wide{c.parent.number} + 1)
        return CliqueError::wrong_number;
    if (Wide{c.header.timestamp} < Wide{c.parent.timestamp} + g.period_ms)
        return CliqueError::timestamp_too_early;
    if (!find_sealer(g, c.header.sealer))
        return CliqueError::unauthorized_sealer;
    const bool turn = g.sealers[c.header.number % g.sealers.size()].address == c.header.sealer;
    if (c.header.difficulty != (turn ? 2u : 1u))
        return CliqueError::wrong_difficulty;
    // A sealer may sign one of SIGNER_LIMIT = floor(N/2) + 1 consecutive blocks: not the parent
    // and the SIGNER_LIMIT − 2 before it.
    const std::size_t window = std::min(g.sealers.size() / 2, c.recent.size());
    if (std::find(c.recent.begin(), c.recent.begin() + static_cast<std::ptrdiff_t>(window), c.header.sealer) !=
        c.recent.begin() + static_cast<std::ptrdiff_t>(window))
        return CliqueError::recently_signed;
    return std::nullopt;
}

std::string describe(const CliqueCase& c, std::optional<CliqueError> got, std::optional<CliqueError> expected)
{
    const auto name = [](std::optional<CliqueError> e) { return e ? std::string(to_string(*e)) : std::string("ok"); };
    return "sealers " + std::to_string(c.genesis.sealers.size()) + ", period " + std::to_string(c.genesis.period_ms) +
           ", parent #" + std::to_string(c.parent.number) + " at " + std::to_string(c.parent.timestamp) + ", header #" +
           std::to_string(c.header.number) + " at " + std::to_string(c.header.timestamp) + " difficulty " +
           std::to_string(c.header.difficulty) + ", " + std::to_string(c.recent.size()) +
           " recent: validate_clique says " + name(got) + ", EIP-225 " + name(expected);
}

void clique(FuzzedDataProvider& in)
{
    const CliqueCase c = clique_case(in);
    const auto got = validate_clique(c.genesis, c.header, c.parent, c.recent);
    const auto expected = reference_clique(c);
    require(got == expected, "validate_clique gives the reference's reason: " + describe(c, got, expected));
    require(signer_limit(c.genesis.sealers.size()) == c.genesis.sealers.size() / 2 + 1, "signer_limit");
}

void schedule(FuzzedDataProvider& in)
{
    CliqueCase c = clique_case(in);
    // The schedule is asked about heads of the node's own tree: stamps are ms of sim time, at
    // most clock.duration (1e6 s), and the period comes from chain.period.
    c.parent.timestamp %= 1'000'000'000;
    c.genesis.period_ms = std::max<std::uint64_t>(1, c.genesis.period_ms % 1'000'000'000);
    const Address self = c.header.sealer;
    SealingSchedule s(c.genesis, self, Rng(in.ConsumeIntegral<std::uint64_t>(), rng_stream::sealer_base));
    s.on_head(c.parent, c.recent);
    require(s.is_sealer() == find_sealer(c.genesis, self).has_value(), "is_sealer: a genesis sealer");
    const auto at = s.seal_time();
    if (!at) {
        CliqueCase probe = c;
        probe.header.number = c.parent.number + 1;
        probe.header.timestamp = c.parent.timestamp + c.genesis.period_ms + 10'000'000;
        probe.header.difficulty = in_turn(c.genesis, probe.header.number, self) ? 2 : 1;
        const auto why = reference_clique(probe);
        require(why == CliqueError::unauthorized_sealer || why == CliqueError::recently_signed ||
                    why == CliqueError::wrong_number,
                "a schedule that never seals names a sealer that may not seal");
        return;
    }
    require(*at >= c.parent.timestamp + c.genesis.period_ms, "the seal time is at least a period after the head");
    CliqueCase sealed = c;
    sealed.header.number = c.parent.number + 1;
    sealed.header.timestamp = *at;
    sealed.header.difficulty = in_turn(c.genesis, sealed.header.number, self) ? 2 : 1;
    if (sealed.header.number == 0)
        return; // a head at the last block number has no child
    require(reference_clique(sealed) == std::nullopt, "a block sealed when the schedule says is valid");
    require(validate_clique(c.genesis, sealed.header, c.parent, c.recent) == std::nullopt,
            "validate_clique accepts a block sealed when the schedule says");
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm::fuzz;
    FuzzedDataProvider in(data, size);
    switch (in.ConsumeIntegralInRange<int>(0, 4)) {
    case 0: transaction(in); break;
    case 1: block(in); break;
    case 2: genesis(in); break;
    case 3: clique(in); break;
    default: schedule(in); break;
    }
    return 0;
}
