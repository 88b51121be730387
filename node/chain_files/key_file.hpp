#pragma once
// A robot's key file: its Ed25519 private key as unencrypted PKCS#8 PEM (keys.hpp), readable by
// its owner only. An edge of swarm::chain: file I/O lives here, errors are exceptions.
#include "node/chain/keys.hpp"

#include <stdexcept>
#include <string>

namespace swarm::chain_files {

/// A key file that cannot be written or read, or holds no Ed25519 key; what() is "PATH: reason".
class KeyFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Writes `key` to `path` (created or replaced) with mode 0600. Throws KeyFileError
/// "PATH: reason" when the file cannot be written.
void write_key_file(const std::string& path, const chain::KeyPair& key);

/// Reads a key written by write_key_file (or `openssl genpkey -algorithm ed25519`). Throws
/// KeyFileError "PATH: reason" when the file cannot be read or holds no Ed25519 key.
chain::KeyPair read_key_file(const std::string& path);

} // namespace swarm::chain_files
