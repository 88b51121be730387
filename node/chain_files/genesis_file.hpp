#pragma once
// genesis.yaml: the run's genesis (node/chain/genesis.hpp) as YAML, written once by swarm-keygen
// and read by every node. An edge of swarm::chain: file I/O and yaml-cpp live here, errors are
// exceptions whose message is one line, "FILE:LINE: key.path: reason".
//
//   chain_id: 1
//   period_ms: 2000
//   sealers:                     # sorted by address, unique
//     - address: "<40 hex digits>"        # first 20 bytes of SHA-256(public_key)
//       public_key: "<64 hex digits>"     # Ed25519
//   contract:
//     r_est: 4
//     delta_r_sync: 2
//     delta_r_async: 1
//     imposed_delay_ms: 10000
//     same_fire_radius_mm: 600
#include "common/file_error.hpp"
#include "node/chain/genesis.hpp"

#include <stdexcept>
#include <string>

namespace swarm::chain_files {

/// Genesis YAML that is malformed or not a valid genesis; what() is "FILE:LINE: key.path: reason".
class GenesisFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The YAML text of `genesis` (every key, in the order above).
std::string genesis_to_yaml(const chain::Genesis& genesis);

/// Parses genesis YAML; `name` stands for the file in messages. Every key is required, unknown
/// keys are errors, and the result passes chain::check(). Throws GenesisFileError.
chain::Genesis genesis_from_yaml(const std::string& text, const std::string& name);

/// Writes genesis_to_yaml(genesis) to `path` (created or replaced). Throws FileError.
void write_genesis_file(const std::string& path, const chain::Genesis& genesis);

/// Reads and parses `path`. Throws FileError (cannot read) or GenesisFileError, naming the file
/// (and line) and the reason.
chain::Genesis read_genesis_file(const std::string& path);

} // namespace swarm::chain_files
