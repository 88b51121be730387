#pragma once
// The messages of chain sync (node/sync/chain_sync.hpp): beacons, relayed blocks and
// transactions, and catch-up. Each kind has its canonical content (which orders two messages that
// agree on everything else) and its size on a radio (node/net's comm model) beside it, so that a
// new kind is written in its protocol and not in the layers that carry it.
#include "node/chain/block.hpp"
#include "node/chain/encoding.hpp"

#include <cstddef>
#include <tuple>
#include <vector>

namespace swarm::sync {

using chain::Block;
using chain::Bytes;
using chain::Hash;
using chain::Transaction;

/// A beacon: what the sender's chain looks like.
struct Status {
    Hash head{};
    chain::BlockNumber height = 0;
    std::uint64_t total_difficulty = 0;
    friend bool operator==(const Status&, const Status&) = default;
};
/// A block the sender sealed or accepted and relays.
struct NewBlock {
    Block block;
    friend bool operator==(const NewBlock&, const NewBlock&) = default;
};
/// A transaction the sender created or accepted into its pool and relays.
struct NewTransaction {
    Transaction tx;
    friend bool operator==(const NewTransaction&, const NewTransaction&) = default;
};
/// Catch-up: "send me your canonical blocks after the first of these you know" (newest first,
/// ending with genesis, geth-style locator), at most `max_blocks`.
struct GetBlocks {
    std::vector<Hash> locator;
    std::uint32_t max_blocks = 0;
    friend bool operator==(const GetBlocks&, const GetBlocks&) = default;
};
/// The answer: consecutive canonical blocks, oldest first.
struct Blocks {
    std::vector<Block> blocks;
    friend bool operator==(const Blocks&, const Blocks&) = default;
};

using ChainSyncMessages = std::tuple<Status, NewBlock, NewTransaction, GetBlocks, Blocks>;

void write_content(chain::Encoder& out, const Status& m);
void write_content(chain::Encoder& out, const NewBlock& m);
void write_content(chain::Encoder& out, const NewTransaction& m);
void write_content(chain::Encoder& out, const GetBlocks& m);
void write_content(chain::Encoder& out, const Blocks& m);

std::size_t wire_bytes(const Status& m);
std::size_t wire_bytes(const NewBlock& m);
std::size_t wire_bytes(const NewTransaction& m);
std::size_t wire_bytes(const GetBlocks& m);
std::size_t wire_bytes(const Blocks& m);

} // namespace swarm::sync
