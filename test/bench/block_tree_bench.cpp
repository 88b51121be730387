// Full block validation throughput (BlockTree::add: context-free check, Clique rules, applying
// the transactions, state root) and the memory the tree holds per 1,000 blocks. Figures only.
#include "node/chain/block_tree.hpp"
#include "node/chain/keys.hpp"

#include <malloc.h>

#include <cstdio>
#include <ctime>
#include <vector>

namespace {

using namespace swarm::chain;

double now_s()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::size_t heap_bytes() { return mallinfo2().uordblks; }

} // namespace

int main()
{
    constexpr std::size_t sealers = 21;
    constexpr BlockNumber blocks = 1000;
    constexpr std::size_t txs_per_block = 10;

    std::vector<KeyPair> keys;
    std::vector<PublicKey> pubs;
    for (std::uint32_t i = 0; i < sealers; ++i) {
        keys.push_back(derive_robot_key(1, i).value());
        pubs.push_back(keys.back().public_key());
    }
    const Genesis genesis = make_genesis(1, 2000, pubs, ContractParams{});
    std::vector<const KeyPair*> by_turn;
    for (const auto& s : genesis.sealers)
        for (const auto& k : keys)
            if (k.address() == s.address)
                by_turn.push_back(&k);

    // Build the chain once: in-turn sealers; the scenario's workload, one fire: the first block
    // reports it, later ones carry confirmations and arrivals (most revert once the switches
    // are on, which costs the same to validate).
    BlockTree builder(genesis);
    std::vector<Block> chain;
    std::vector<std::uint64_t> nonces(sealers, 0);
    for (BlockNumber n = 1; n <= blocks; ++n) {
        std::vector<Transaction> txs;
        for (std::size_t j = 0; j < txs_per_block; ++j) {
            const std::size_t who = (n * txs_per_block + j) % sealers;
            Transaction tx;
            tx.nonce = nonces[who]++;
            if (n == 1 && j == 0)
                tx.call = ReportFire{Location{500, -200}};
            else if (j % 2 == 0)
                tx.call = ConfirmFire{0};
            else
                tx.call = ConfirmArrival{0};
            sign(tx, genesis.chain_id, *by_turn[who]);
            txs.push_back(tx);
        }
        const auto& head = builder.head();
        chain.push_back(build_block(genesis, head.header, builder.head_hash(), builder.head_state(), txs, n * 2000,
                                    *by_turn[n % sealers]));
        if (chain.back().transactions.size() != txs_per_block ||
            builder.add(chain.back(), n * 2000).status != AddStatus::accepted) {
            std::fprintf(stderr, "block_tree_bench: block %llu did not build\n", static_cast<unsigned long long>(n));
            return 1;
        }
    }

    const std::size_t heap_before = heap_bytes();
    const double start = now_s();
    {
        BlockTree tree(genesis);
        for (const auto& b : chain)
            if (tree.add(b, b.header.timestamp).status != AddStatus::accepted)
                return 1;
        const double seconds = now_s() - start;
        const std::size_t heap_after = heap_bytes();
        std::printf("block_tree_bench: %zu sealers, %llu blocks of %zu transactions each (one fire)\n", sealers,
                    static_cast<unsigned long long>(blocks), txs_per_block);
        std::printf("  full validation (BlockTree::add)   %8.0f blocks/s  (%.0f transactions/s)\n",
                    static_cast<double>(blocks) / seconds, static_cast<double>(blocks * txs_per_block) / seconds);
        std::printf("  heap held by the tree               %8.2f MiB per 1,000 blocks\n",
                    static_cast<double>(heap_after - heap_before) / (1024.0 * 1024.0) * 1000.0 /
                        static_cast<double>(blocks));
    }
    return 0;
}
