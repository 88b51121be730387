#pragma once
// The default fixture of the chain tests: a genesis of five robots whose keys are derived from a
// constant seed, signed transactions and sealed blocks built from them, and helpers for the
// decoder tests. Tests change only what differs.
#include "node/chain/block.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace swarm::chain::test {

inline constexpr std::uint64_t fixture_seed = 42;
inline constexpr std::uint32_t fixture_chain_id = 7;
inline constexpr std::uint32_t fixture_robots = 5;

/// Robot `i`'s key in every test (derive_robot_key is deterministic).
inline KeyPair robot_key(std::uint32_t i) { return derive_robot_key(fixture_seed, i).value(); }

/// A key that is not in the genesis.
inline KeyPair outsider_key() { return derive_robot_key(fixture_seed + 1, 0).value(); }

inline Genesis default_genesis()
{
    std::vector<PublicKey> keys;
    for (std::uint32_t i = 0; i < fixture_robots; ++i)
        keys.push_back(robot_key(i).public_key());
    return make_genesis(fixture_chain_id, 2000, keys, ContractParams{});
}

/// One call of each kind.
inline std::vector<Call> every_call()
{
    return {ReportFire{Location{1'000, -2'000}}, ConfirmFire{3}, ConfirmArrival{0xDEADBEEF}};
}

/// `attester`'s signed word that it saw `subject` at `at` (time `t`) at fire `fire`.
inline Attestation attestation(const KeyPair& attester, const KeyPair& subject, FireId fire, Location at,
                               TimestampMs t = 24'000, std::uint32_t chain_id = fixture_chain_id)
{
    Attestation a;
    a.fire = fire;
    a.subject = subject.address();
    a.time_ms = t;
    a.subject_at = at;
    sign(a, chain_id, attester);
    return a;
}

inline Transaction signed_tx(const KeyPair& key, std::uint64_t nonce, const Call& call,
                             std::uint32_t chain_id = fixture_chain_id)
{
    Transaction tx;
    tx.nonce = nonce;
    tx.call = call;
    sign(tx, chain_id, key);
    return tx;
}

/// A block of `txs`, sealed by `key`, with the right tx root.
inline Block sealed_block(const KeyPair& key, std::vector<Transaction> txs, std::uint32_t difficulty = 2)
{
    Block b;
    b.header.parent = sha256(Bytes{1, 2, 3});
    b.header.number = 12;
    b.header.timestamp = 24'000;
    b.header.difficulty = difficulty;
    b.header.state_root = sha256(Bytes{4, 5, 6});
    b.transactions = std::move(txs);
    b.header.tx_root = tx_root(b.transactions);
    seal(b, key);
    return b;
}

/// Three transactions from three robots, one of each call.
inline std::vector<Transaction> some_txs()
{
    std::vector<Transaction> txs;
    const auto calls = every_call();
    for (std::uint32_t i = 0; i < calls.size(); ++i)
        txs.push_back(signed_tx(robot_key(i), i, calls[i]));
    return txs;
}

/// Random byte strings, the same ones every run (seeded).
inline std::vector<Bytes> random_inputs(std::size_t count, std::size_t max_size, std::uint32_t seed = 1)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> size(0, max_size);
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<Bytes> out;
    for (std::size_t i = 0; i < count; ++i) {
        Bytes b(size(rng));
        for (auto& x : b)
            x = static_cast<std::uint8_t>(byte(rng));
        out.push_back(std::move(b));
    }
    return out;
}

/// `b` with bit `bit` flipped.
inline Bytes flip_bit(Bytes b, std::size_t bit)
{
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    return b;
}
template <std::size_t N> std::array<std::uint8_t, N> flip_bit(std::array<std::uint8_t, N> a, std::size_t bit)
{
    a[bit / 8] = static_cast<std::uint8_t>(a[bit / 8] ^ (1u << (bit % 8)));
    return a;
}

/// Writes a big-endian u32 at `offset` (to forge counts in valid encodings).
inline void put_u32(Bytes& b, std::size_t offset, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b[offset + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}

inline Bytes prefix(const Bytes& b, std::size_t n)
{
    return Bytes(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
}

class ChainFixture : public ::testing::Test {
protected:
    Genesis genesis = default_genesis();
};

} // namespace swarm::chain::test
