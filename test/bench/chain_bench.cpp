// CPU cost of the chain's crypto as a node pays it: Ed25519 sign and verify through OpenSSL's EVP
// API (node/chain/keys.hpp), and the context-free check of a block of 10 transactions (11
// signature verifications, 12 hashes). Each figure runs for 1 s of wall time, or for N iterations
// with `bench_chain N`. Compare with `openssl speed ed25519` (chain_bench.sh runs both).
#include "node/chain/block.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {

using namespace swarm::chain;

double now_s()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Calls `op` for 1 s (iterations == 0) or `iterations` times; returns calls per second.
template <class Op> double rate(unsigned long iterations, Op&& op)
{
    const double start = now_s();
    unsigned long n = 0;
    double elapsed = 0.0;
    while (true) {
        op();
        ++n;
        if (iterations ? n >= iterations : (n % 16 == 0 && (elapsed = now_s() - start) >= 1.0))
            break;
    }
    if (iterations)
        elapsed = now_s() - start;
    return static_cast<double>(n) / elapsed;
}

} // namespace

int main(int argc, char** argv)
{
    const unsigned long iterations = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 0;

    std::vector<KeyPair> keys;
    std::vector<PublicKey> public_keys;
    for (std::uint32_t r = 0; r < 21; ++r) {
        keys.push_back(derive_robot_key(1, r).value());
        public_keys.push_back(keys.back().public_key());
    }
    const Genesis genesis = make_genesis(1, 2000, public_keys, ContractParams{});

    Transaction tx;
    tx.call = ConfirmFire{0};
    const Bytes payload = signing_payload(genesis.chain_id, tx); // a transaction's signing payload
    const Signature sig = keys[0].sign(payload);

    unsigned sink = 0; // keeps the compiler from dropping the work
    const double sign_rate = rate(iterations, [&] { sink += keys[0].sign(payload)[0]; });
    const double verify_rate = rate(iterations, [&] { sink += verify(keys[0].public_key(), payload, sig); });

    Block block;
    block.header.number = 1;
    block.header.timestamp = 2000;
    block.header.difficulty = 2;
    for (std::uint32_t i = 0; i < 10; ++i) {
        Transaction t;
        t.nonce = i;
        t.call = i == 0 ? Call{ReportFire{Location{100, 200}}} : Call{ConfirmFire{0}};
        sign(t, genesis.chain_id, keys[i]);
        block.transactions.push_back(t);
    }
    block.header.tx_root = tx_root(block.transactions);
    seal(block, keys[1]);
    if (check(block, genesis)) {
        std::fprintf(stderr, "bench_chain: the benchmark block does not pass check()\n");
        return 1;
    }
    const Bytes encoded = encode(block);
    const double check_rate = rate(iterations, [&] { sink += check(block, genesis).has_value(); });
    const double decode_check_rate = rate(iterations, [&] { sink += decode_and_check_block(encoded, genesis).ok(); });

    std::printf("bench_chain: OpenSSL EVP Ed25519, %s\n", iterations ? "fixed iterations" : "1 s each");
    std::printf("  %-30s %10.0f /s  (%zu-byte tx signing payload)\n", "ed25519 sign", sign_rate, payload.size());
    std::printf("  %-30s %10.0f /s\n", "ed25519 verify", verify_rate);
    std::printf("  %-30s %10.0f blocks/s  (%.0f signature verifications/s)\n", "check(block of 10 txs)", check_rate,
                11 * check_rate);
    const std::string label = "decode+check (" + std::to_string(encoded.size()) + " bytes)";
    std::printf("  %-30s %10.0f blocks/s\n", label.c_str(), decode_check_rate);
    return sink == 0xFFFFFFFF ? 1 : 0;
}
