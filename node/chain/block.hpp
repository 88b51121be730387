#pragma once
#include "node/chain/transaction.hpp"

namespace swarm::chain {

struct BlockHeader {
    Hash parent{};
    BlockNumber number = 0;
    TimestampMs timestamp = 0; ///< ms of sim time
    Address sealer{};
    std::uint32_t difficulty = 0; ///< EIP-225: 2 in turn, 1 out of turn
    Hash tx_root{};
    Hash state_root{}; ///< after applying this block's transactions
    friend bool operator==(const BlockHeader&, const BlockHeader&) = default;
};

struct Block {
    BlockHeader header;
    std::vector<Transaction> transactions;
    Signature seal{}; ///< the sealer's signature over the seal hash of the header
    friend bool operator==(const Block&, const Block&) = default;
};

} // namespace swarm::chain
