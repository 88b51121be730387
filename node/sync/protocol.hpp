#pragma once
// What every protocol of a robot's chain node is handed for a step: the chain's genesis, the
// robot's key, its peer layer and the step's time. The node (sync_node.hpp) owns them; a protocol
// keeps only its own state, so that a node can be moved.
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/sync/peer_layer.hpp"

namespace swarm::sync {

struct StepContext {
    const chain::Genesis& genesis;
    const chain::KeyPair& key;
    PeerLayer& peers;
    chain::TimestampMs now;
};

} // namespace swarm::sync
