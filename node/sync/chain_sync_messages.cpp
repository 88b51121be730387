#include "node/sync/chain_sync_messages.hpp"

#include "node/chain/transaction.hpp"

namespace swarm::sync {

namespace {
constexpr std::size_t hash_bytes = 32;
}

void write_content(chain::Encoder& out, const Status& m)
{
    out.fixed(m.head);
    out.u64(m.height);
    out.u64(m.total_difficulty);
}

void write_content(chain::Encoder& out, const NewBlock& m) { out.bytes(chain::encode(m.block)); }

void write_content(chain::Encoder& out, const NewTransaction& m) { out.bytes(chain::encode(m.tx)); }

void write_content(chain::Encoder& out, const GetBlocks& m)
{
    out.count(m.locator.size());
    for (const Hash& h : m.locator)
        out.fixed(h);
    out.u32(m.max_blocks);
}

void write_content(chain::Encoder& out, const Blocks& m)
{
    out.count(m.blocks.size());
    for (const Block& b : m.blocks)
        out.bytes(chain::encode(b));
}

std::size_t wire_bytes(const Status&) { return hash_bytes + 8 + 8; }

std::size_t wire_bytes(const NewBlock& m) { return chain::encode(m.block).size(); }

std::size_t wire_bytes(const NewTransaction& m) { return chain::encode(m.tx).size(); }

std::size_t wire_bytes(const GetBlocks& m) { return 4 + hash_bytes * m.locator.size() + 4; }

std::size_t wire_bytes(const Blocks& m)
{
    std::size_t bytes = 4;
    for (const auto& b : m.blocks)
        bytes += chain::encode(b).size();
    return bytes;
}

} // namespace swarm::sync
