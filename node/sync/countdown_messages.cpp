#include "node/sync/countdown_messages.hpp"

#include <string_view>

namespace swarm::sync {

namespace {

constexpr std::string_view holding_tag = "swarmswitch/holding";
constexpr std::string_view countdown_tag = "swarmswitch/countdown";

void tag(chain::Encoder& out, std::string_view t)
{
    for (const char c : t)
        out.u8(static_cast<std::uint8_t>(c));
}

bool signed_by(const chain::Genesis& genesis, const chain::Address& who, const chain::Bytes& payload,
               const chain::Signature& signature)
{
    const auto index = genesis.sealer_index(who);
    return index && chain::verify(genesis.sealers[*index].key, payload, signature);
}

} // namespace

chain::Bytes holding_payload(std::uint32_t chain_id, chain::FireId fire, const chain::Hash& ready_block,
                             const chain::Address& holder)
{
    chain::Encoder out;
    tag(out, holding_tag);
    out.u32(chain_id);
    out.u32(fire);
    out.fixed(ready_block);
    out.fixed(holder);
    return out.take();
}

chain::Bytes countdown_payload(std::uint32_t chain_id, const Countdown& c)
{
    chain::Encoder out;
    tag(out, countdown_tag);
    out.u32(chain_id);
    out.u32(c.fire);
    out.fixed(c.ready_block);
    out.count(c.holders.size());
    for (const auto& h : c.holders)
        out.fixed(h.holder);
    out.boolean(c.steps.has_value());
    out.u32(c.steps.value_or(0));
    out.fixed(c.signer);
    return out.take();
}

void sign(Countdown& c, std::uint32_t chain_id, const chain::KeyPair& key)
{
    for (auto& h : c.holders)
        if (h.holder == key.address())
            h.signature = key.sign(holding_payload(chain_id, c.fire, c.ready_block, h.holder));
    c.signer = key.address();
    c.signature = key.sign(countdown_payload(chain_id, c));
}

bool verify(const Countdown& c, const chain::Genesis& genesis)
{
    if (!signed_by(genesis, c.signer, countdown_payload(genesis.chain_id, c), c.signature))
        return false;
    for (const auto& h : c.holders)
        if (!signed_by(genesis, h.holder, holding_payload(genesis.chain_id, c.fire, c.ready_block, h.holder),
                       h.signature))
            return false;
    return true;
}

void write_content(chain::Encoder& out, const Countdown& m)
{
    out.bytes(countdown_payload(0, m)); // every field but the signatures
    out.fixed(m.signature);
    for (const auto& h : m.holders)
        out.fixed(h.signature);
}

std::size_t wire_bytes(const Countdown& m)
{
    constexpr std::size_t hash_bytes = 32, address_bytes = 20, signature_bytes = 64;
    return 4 + hash_bytes + 4 + (address_bytes + signature_bytes) * m.holders.size() + 4 + address_bytes +
           signature_bytes;
}

} // namespace swarm::sync
