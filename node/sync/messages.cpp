#include "node/sync/messages.hpp"

namespace swarm::sync {

chain::Bytes content(const Payload& payload)
{
    chain::Encoder out;
    std::visit([&](const auto& p) { write_content(out, p); }, payload);
    return out.take();
}

std::size_t wire_bytes(const Payload& payload)
{
    return std::visit([](const auto& p) { return wire_bytes(p); }, payload);
}

} // namespace swarm::sync
