#pragma once
// A robot's key file: its Ed25519 private key as unencrypted PKCS#8 PEM (keys.hpp), readable by
// its owner only. An edge of swarm::chain: file I/O lives here, errors are exceptions.
#include "node/chain/keys.hpp"

#include <string>

namespace swarm::chain_files {

/// Writes `key` to `path` (created or replaced) with mode 0600. Throws std::runtime_error
/// "PATH: reason" when the file cannot be written.
void write_key_file(const std::string& path, const chain::KeyPair& key);

/// Reads a key written by write_key_file (or `openssl genpkey -algorithm ed25519`). Throws
/// std::runtime_error "PATH: reason" when the file cannot be read or holds no Ed25519 key.
chain::KeyPair read_key_file(const std::string& path);

} // namespace swarm::chain_files
