#pragma once
// A default chain for consensus tests: N sealers with constant keys, the default contract,
// helpers to seal blocks and sign transactions. Tests change only what differs.
#include "node/chain/block_tree.hpp"
#include "node/chain/clique.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace swarm::chain::test {

inline std::vector<KeyPair> make_keys(std::size_t n)
{
    std::vector<KeyPair> keys;
    for (std::uint32_t i = 0; i < n; ++i)
        keys.push_back(derive_robot_key(42, i).value());
    return keys;
}

inline Genesis make_test_genesis(const std::vector<KeyPair>& keys, std::uint64_t period_ms = 2000)
{
    std::vector<PublicKey> pubs;
    for (const auto& k : keys)
        pubs.push_back(k.public_key());
    return make_genesis(1, period_ms, pubs, ContractParams{});
}

/// Keys ordered as the genesis sealers: sealer(i) is in turn for blocks n with n mod N == i.
struct ChainFixture {
    explicit ChainFixture(std::size_t n = 5) : unordered(make_keys(n)), genesis(make_test_genesis(unordered))
    {
        for (const auto& s : genesis.sealers)
            for (const auto& k : unordered)
                if (k.address() == s.address)
                    sealers.push_back(k);
    }
    const KeyPair& sealer(std::size_t i) const { return sealers.at(i); }
    std::size_t in_turn_for(BlockNumber n) const { return n % sealers.size(); }

    /// A block on `parent` in `tree`, sealed by sealer(i) at `now` with `txs`.
    Block child(const BlockTree& tree, const Hash& parent, std::size_t i, TimestampMs now,
                std::vector<Transaction> txs = {}) const
    {
        return build_block(genesis, tree.find(parent)->header, parent, *tree.state_of(parent), txs, now, sealer(i));
    }

    Transaction tx(std::size_t i, std::uint64_t nonce, Call call = ReportFire{Location{100, 200}}) const
    {
        Transaction t;
        t.nonce = nonce;
        t.call = call;
        sign(t, genesis.chain_id, sealer(i));
        return t;
    }

    std::vector<KeyPair> unordered;
    Genesis genesis;
    std::vector<KeyPair> sealers;
};

} // namespace swarm::chain::test
