#pragma once
#include "node/chain/types.hpp"

#include <string_view>

namespace swarm::chain {

/// SHA-256 (OpenSSL EVP).
Hash sha256(const std::uint8_t* data, std::size_t size);
inline Hash sha256(const Bytes& b) { return sha256(b.data(), b.size()); }

/// SHA-256 over a domain tag and the data: a transaction hash can never equal a header hash.
Hash tagged_hash(std::string_view tag, const Bytes& data);

/// Address = first 20 bytes of SHA-256(public key).
Address address_of(const PublicKey& key);

} // namespace swarm::chain
