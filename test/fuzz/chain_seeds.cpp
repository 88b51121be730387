// Writes test/fuzz/corpus/chain_codec/'s seeds from real values: the chain unit tests' fixture
// (test/unit/chain/fixture.hpp: five robots of seed 42, chain 7) and the genesis of the default
// scenario (config/default.yaml: 21 robots, seed 1). Not a fuzz target: run once by hand,
// `build-fuzz/test/fuzz/chain_seeds test/fuzz/corpus/chain_codec`, and commit what it writes.
#include "config/loader.hpp"
#include "node/chain/block.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/hash.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"
#include "node/robot/run_chain.hpp"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace swarm::chain;

KeyPair robot_key(std::uint32_t i) { return derive_robot_key(42, i).value(); }

Transaction signed_tx(std::uint32_t robot, std::uint64_t nonce, const Call& call)
{
    Transaction tx;
    tx.nonce = nonce;
    tx.call = call;
    sign(tx, 7, robot_key(robot));
    return tx;
}

Block sealed_block(std::uint32_t robot, std::vector<Transaction> txs)
{
    Block b;
    b.header.parent = sha256(Bytes{1, 2, 3});
    b.header.number = 12;
    b.header.timestamp = 24'000;
    b.header.difficulty = 2;
    b.header.state_root = sha256(Bytes{4, 5, 6});
    b.transactions = std::move(txs);
    b.header.tx_root = tx_root(b.transactions);
    seal(b, robot_key(robot));
    return b;
}

void write(const std::string& dir, const std::string& name, const Bytes& bytes)
{
    std::ofstream out(dir + "/" + name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out)
        std::fprintf(stderr, "chain_seeds: cannot write %s/%s\n", dir.c_str(), name.c_str());
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: chain_seeds DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const std::vector<Transaction> txs = {signed_tx(0, 0, ReportFire{Location{1'000, -2'000}}),
                                          signed_tx(1, 1, ConfirmFire{3}), signed_tx(2, 2, ConfirmArrival{0xDEADBEEF})};
    write(dir, "tx-report-fire", encode(txs[0]));
    write(dir, "tx-confirm-fire", encode(txs[1]));
    write(dir, "tx-confirm-arrival", encode(txs[2]));
    const Block block = sealed_block(1, txs);
    write(dir, "block-three-txs", encode(block));
    write(dir, "block-empty", encode(sealed_block(3, {})));
    write(dir, "header", encode(block.header));

    std::vector<PublicKey> keys;
    for (std::uint32_t i = 0; i < 5; ++i)
        keys.push_back(robot_key(i).public_key());
    write(dir, "genesis-five-robots", encode(make_genesis(7, 2000, keys, ContractParams{})));
    const auto run =
        swarm::robot::run_chain(swarm::load_config(std::string(SWARM_SOURCE_DIR) + "/config/default.yaml"));
    write(dir, "genesis-default-scenario", encode(run.genesis));
    return 0;
}
