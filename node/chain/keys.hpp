#pragma once
// Ed25519 keys through OpenSSL 3's EVP API. Ed25519 signatures are
// deterministic (RFC 8032 §5.1.6), so the same key and message always give the same signature and
// reruns of a simulation give identical block hashes. Nothing here throws: construction and PEM
// parsing return a Result, verification returns a bool.
#include "node/chain/result.hpp"
#include "node/chain/types.hpp"

#include <openssl/types.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace swarm::chain {

/// An Ed25519 private key as RFC 8032 defines it: 32 bytes, every value valid.
using KeySeed = std::array<std::uint8_t, 32>;

/// Why a key could not be made, read or written.
enum class KeyError {
    invalid_pem,     ///< not a PEM-encoded PKCS#8 private key
    not_ed25519,     ///< a valid private key of another algorithm
    openssl_failure, ///< OpenSSL refused a valid input (out of memory, provider not loaded)
};
std::string_view to_string(KeyError e);

/// An Ed25519 key pair. Copies share the same immutable OpenSSL key, which OpenSSL allows to be
/// used for signing from several threads at once.
class KeyPair {
public:
    /// The key whose RFC 8032 private key is `seed`; the same seed always gives the same key.
    static Result<KeyPair, KeyError> from_seed(const KeySeed& seed);
    /// Reads an unencrypted PKCS#8 PEM private key ("-----BEGIN PRIVATE KEY-----").
    static Result<KeyPair, KeyError> from_pem(std::string_view pem);

    const PublicKey& public_key() const { return m_public_key; }
    const Address& address() const { return m_address; }

    /// The RFC 8032 signature of `message`. OpenSSL can fail here only when it cannot allocate;
    /// the result is then all zero, which verify() rejects for every key, so the failure shows up
    /// as an invalid signature rather than going unnoticed.
    Signature sign(const std::uint8_t* message, std::size_t size) const;
    Signature sign(const Bytes& message) const { return sign(message.data(), message.size()); }

    /// Unencrypted PKCS#8 PEM. It holds the private key: whoever reads it can sign as this key.
    Result<std::string, KeyError> to_pem() const;

private:
    explicit KeyPair(std::shared_ptr<EVP_PKEY> key, const PublicKey& public_key);

    std::shared_ptr<EVP_PKEY> m_key;
    PublicKey m_public_key{};
    Address m_address{};
};

/// True when `signature` is a valid RFC 8032 signature of `message` by `key`. False for every
/// invalid input (a key that is not a curve point, a non-canonical S, a flipped bit).
bool verify(const PublicKey& key, const std::uint8_t* message, std::size_t size, const Signature& signature);
inline bool verify(const PublicKey& key, const Bytes& message, const Signature& signature)
{
    return verify(key, message.data(), message.size(), signature);
}

/// Robot `robot`'s key for a simulation run with scenario seed `seed`: the seed of the key is
/// SHA-256 of a domain tag, `seed` and `robot`. These keys are NOT secret: anyone who knows the
/// scenario seed can compute every robot's private key. They exist so that two runs of the same
/// (config, seed) give identical keys and therefore identical block hashes. A deployment on real
/// robots must generate its keys from a secure random source instead.
Result<KeyPair, KeyError> derive_robot_key(std::uint64_t seed, std::uint32_t robot);

} // namespace swarm::chain
