#pragma once
// A run's chain identity from its config: every robot's key and the genesis. swarm-keygen
// writes it to files; swarm-sim uses it in memory; both get the same bytes.
#include "config/scenario.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"

#include <vector>

namespace swarm::robot {

/// The swarm's only chain; the id still goes into every transaction signature.
inline constexpr std::uint32_t chain_id = 1;

struct RunChain {
    std::vector<chain::KeyPair> keys; ///< keys[k] is robot k's
    chain::Genesis genesis;
};

/// The contract parameters of config.glbs (Δt in ms; a second report within the fire patch's
/// diameter is the same fire).
chain::ContractParams contract_params(const ScenarioConfig& config);

/// Robot k's key is derive_robot_key(config.seed, k); the genesis lists all of them as sealers.
/// Throws std::runtime_error if a key cannot be derived or the genesis is invalid.
RunChain run_chain(const ScenarioConfig& config);

} // namespace swarm::robot
