#pragma once
// The messages of attestation (node/sync/attestation.hpp, issue 13's defence against a false
// arrival), with each kind's canonical content and size on a radio beside it.
#include "node/chain/encoding.hpp"
#include "node/chain/types.hpp"

#include <cstddef>
#include <tuple>

namespace swarm::sync {

/// "Attest that you see me": sent by a robot that reached `fire` to its neighbours. `subject` is
/// the sender's address, which the answer signs.
struct AttestationRequest {
    chain::FireId fire = 0;
    chain::Address subject{};
    friend bool operator==(const AttestationRequest&, const AttestationRequest&) = default;
};
/// The answer of a neighbour whose range-and-bearing sensor sees the requester.
struct AttestationAnswer {
    chain::Attestation attestation;
    friend bool operator==(const AttestationAnswer&, const AttestationAnswer&) = default;
};

using AttestationMessages = std::tuple<AttestationRequest, AttestationAnswer>;

void write_content(chain::Encoder& out, const AttestationRequest& m);
void write_content(chain::Encoder& out, const AttestationAnswer& m);

std::size_t wire_bytes(const AttestationRequest& m);
std::size_t wire_bytes(const AttestationAnswer& m);

} // namespace swarm::sync
