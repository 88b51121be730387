#include "node/chain/hash.hpp"

#include <openssl/evp.h>

#include <algorithm>

namespace swarm::chain {

Hash sha256(const std::uint8_t* data, std::size_t size)
{
    Hash h{};
    unsigned int len = 0;
    EVP_Digest(data, size, h.data(), &len, EVP_sha256(), nullptr);
    return h;
}

Hash tagged_hash(std::string_view tag, const Bytes& data)
{
    Bytes buf(tag.begin(), tag.end());
    buf.push_back(0);
    buf.insert(buf.end(), data.begin(), data.end());
    return sha256(buf);
}

Address address_of(const PublicKey& key)
{
    const Hash h = sha256(key.data(), key.size());
    Address a{};
    std::copy_n(h.begin(), a.size(), a.begin());
    return a;
}

} // namespace swarm::chain
