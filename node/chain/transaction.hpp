#pragma once
#include "node/chain/types.hpp"

namespace swarm::chain {

/// A signed call to the GLBS contract. The signature covers (chain id, from, nonce, call).
struct Transaction {
    Address from{};
    std::uint64_t nonce = 0; ///< the sender's n-th transaction, from 0
    Call call;
    Signature signature{};
    friend bool operator==(const Transaction&, const Transaction&) = default;
};

} // namespace swarm::chain
