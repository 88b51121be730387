#include "node/sync/attestation_messages.hpp"

#include "node/chain/transaction.hpp"

namespace swarm::sync {

void write_content(chain::Encoder& out, const AttestationRequest& m)
{
    out.u32(m.fire);
    out.fixed(m.subject);
}

void write_content(chain::Encoder& out, const AttestationAnswer& m)
{
    out.bytes(chain::attestation_payload(0, m.attestation));
    out.fixed(m.attestation.signature);
}

std::size_t wire_bytes(const AttestationRequest& m) { return 4 + m.subject.size(); }

std::size_t wire_bytes(const AttestationAnswer& m)
{
    return chain::attestation_payload(0, m.attestation).size() + m.attestation.signature.size();
}

} // namespace swarm::sync
