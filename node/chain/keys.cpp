#include "node/chain/keys.hpp"

#include "node/chain/encoding.hpp"
#include "node/chain/hash.hpp"

#include <openssl/bio.h>
#include <openssl/crypto.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>

#include <algorithm>

namespace swarm::chain {
namespace {

// RAII for the OpenSSL objects that live only inside one function.
struct BioFree {
    void operator()(BIO* b) const { BIO_free(b); }
};
struct MdCtxFree {
    void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};
struct PkeyFree {
    void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
using BioPtr = std::unique_ptr<BIO, BioFree>;
using MdCtxPtr = std::unique_ptr<EVP_MD_CTX, MdCtxFree>;
using PkeyPtr = std::unique_ptr<EVP_PKEY, PkeyFree>;

// A PEM that large is not a key; the bound also keeps the length inside BIO_new_mem_buf's int.
constexpr std::size_t max_pem_size = 64 * 1024;

// OpenSSL records why a call failed in a per-thread queue; we report our own reason instead, and
// clear the queue so that an old entry never shows up in someone else's error later.
template <class T, class E> Result<T, E> fail(E e)
{
    ERR_clear_error();
    return e;
}

// The default PEM password callback prompts on the terminal; a key file is never encrypted here,
// so an encrypted one must fail instead of blocking a robot process on stdin.
int no_password(char*, int, int, void*) { return 0; }

// OpenSSL treats a null message pointer as "no message" only on some paths; an empty std::vector
// may hand us one, so point at a real (unused) byte instead.
const std::uint8_t* nonnull(const std::uint8_t* p)
{
    static constexpr std::uint8_t no_bytes = 0;
    return p ? p : &no_bytes;
}

} // namespace

std::string_view to_string(KeyError e)
{
    switch (e) {
    case KeyError::invalid_pem: return "invalid_pem";
    case KeyError::not_ed25519: return "not_ed25519";
    case KeyError::openssl_failure: return "openssl_failure";
    }
    return "unknown";
}

KeyPair::KeyPair(std::shared_ptr<EVP_PKEY> key, const PublicKey& public_key)
    : m_key(std::move(key)), m_public_key(public_key), m_address(address_of(public_key))
{
}

namespace {

// The 32-byte public key of an Ed25519 EVP_PKEY.
Result<PublicKey, KeyError> raw_public_key(EVP_PKEY* key)
{
    PublicKey pk{};
    std::size_t len = pk.size();
    if (EVP_PKEY_get_raw_public_key(key, pk.data(), &len) != 1 || len != pk.size())
        return fail<PublicKey>(KeyError::openssl_failure);
    return pk;
}

} // namespace

Result<KeyPair, KeyError> KeyPair::from_seed(const KeySeed& seed)
{
    PkeyPtr key(EVP_PKEY_new_raw_private_key(EVP_PKEY_ED25519, nullptr, seed.data(), seed.size()));
    if (!key)
        return fail<KeyPair>(KeyError::openssl_failure);
    const auto pk = raw_public_key(key.get());
    if (!pk)
        return pk.error();
    return KeyPair(std::shared_ptr<EVP_PKEY>(key.release(), PkeyFree{}), *pk);
}

Result<KeyPair, KeyError> KeyPair::from_pem(std::string_view pem)
{
    if (pem.empty() || pem.size() > max_pem_size)
        return KeyError::invalid_pem;
    BioPtr bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
    if (!bio)
        return fail<KeyPair>(KeyError::openssl_failure);
    PkeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, no_password, nullptr));
    if (!key)
        return fail<KeyPair>(KeyError::invalid_pem);
    if (EVP_PKEY_get_id(key.get()) != EVP_PKEY_ED25519)
        return fail<KeyPair>(KeyError::not_ed25519);
    const auto pk = raw_public_key(key.get());
    if (!pk)
        return pk.error();
    return KeyPair(std::shared_ptr<EVP_PKEY>(key.release(), PkeyFree{}), *pk);
}

Signature KeyPair::sign(const std::uint8_t* message, std::size_t size) const
{
    Signature sig{};
    MdCtxPtr ctx(EVP_MD_CTX_new());
    // RFC 8032: Ed25519 hashes the message itself (SHA-512), so EVP takes no digest ("pure" mode).
    std::size_t len = sig.size();
    if (!ctx || EVP_DigestSignInit(ctx.get(), nullptr, nullptr, nullptr, m_key.get()) != 1 ||
        EVP_DigestSign(ctx.get(), sig.data(), &len, nonnull(message), size) != 1 || len != sig.size()) {
        ERR_clear_error();
        return Signature{}; // documented: all zero never verifies
    }
    return sig;
}

Result<std::string, KeyError> KeyPair::to_pem() const
{
    BioPtr bio(BIO_new(BIO_s_mem()));
    if (!bio)
        return fail<std::string>(KeyError::openssl_failure);
    // OpenSSL 3 writes Ed25519 private keys as PKCS#8 ("BEGIN PRIVATE KEY"), unencrypted here.
    if (PEM_write_bio_PrivateKey(bio.get(), m_key.get(), nullptr, nullptr, 0, nullptr, nullptr) != 1)
        return fail<std::string>(KeyError::openssl_failure);
    char* data = nullptr;
    const long len = BIO_get_mem_data(bio.get(), &data);
    if (len <= 0 || !data)
        return fail<std::string>(KeyError::openssl_failure);
    std::string pem(data, static_cast<std::size_t>(len));
    OPENSSL_cleanse(data, static_cast<std::size_t>(len)); // the buffer held the private key
    return pem;
}

bool verify(const PublicKey& key, const std::uint8_t* message, std::size_t size, const Signature& signature)
{
    PkeyPtr pkey(EVP_PKEY_new_raw_public_key(EVP_PKEY_ED25519, nullptr, key.data(), key.size()));
    MdCtxPtr ctx(EVP_MD_CTX_new());
    // EVP_DigestVerify returns 1 for a valid signature, 0 for an invalid one, < 0 on errors; an
    // invalid key (not a curve point) or a non-canonical S (RFC 8032 §5.1.7) are 0 or < 0.
    const bool ok = pkey && ctx && EVP_DigestVerifyInit(ctx.get(), nullptr, nullptr, nullptr, pkey.get()) == 1 &&
                    EVP_DigestVerify(ctx.get(), signature.data(), signature.size(), nonnull(message), size) == 1;
    if (!ok)
        ERR_clear_error();
    return ok;
}

Result<KeyPair, KeyError> derive_robot_key(std::uint64_t seed, std::uint32_t robot)
{
    Encoder e;
    e.u64(seed);
    e.u32(robot);
    // Simulation keys, reproducible from (config, seed) — not secret (keys.hpp).
    const Hash h = tagged_hash("swarmswitch/robot-key/v1", e.data());
    KeySeed s{};
    std::copy(h.begin(), h.end(), s.begin());
    return KeyPair::from_seed(s);
}

} // namespace swarm::chain
