#include "node/sync/attestation.hpp"

#include "node/chain/transaction.hpp"

namespace swarm::sync {

void Attestations::send_requests(StepContext& c)
{
    if (!m_wanted)
        return;
    for (const RobotId n : c.peers.neighbours())
        c.peers.send(n, AttestationRequest{*m_wanted, c.key.address()});
    m_asked.insert(*m_wanted);
    m_wanted.reset();
}

std::vector<chain::Attestation> Attestations::attestations(chain::FireId fire, chain::TimestampMs since) const
{
    std::vector<chain::Attestation> out;
    for (auto it = m_kept.lower_bound({fire, chain::Address{}}); it != m_kept.end() && it->first.first == fire; ++it)
        if (it->second.time_ms >= since)
            out.push_back(it->second);
    return out;
}

void Attestations::on(StepContext& c, RobotId from, const AttestationRequest& request, StepReport&)
{
    // Only what this robot's own sensor shows: a neighbour it does not see gets no answer.
    const auto seen = m_sightings.find(from);
    if (seen == m_sightings.end())
        return;
    chain::Attestation a;
    a.fire = request.fire;
    a.subject = request.subject;
    a.time_ms = c.now;
    a.subject_at = seen->second;
    chain::sign(a, c.genesis.chain_id, c.key);
    c.peers.send(from, AttestationAnswer{a});
}

void Attestations::on(StepContext& c, RobotId from, const AttestationAnswer& answer, StepReport& report)
{
    const auto& attestation = answer.attestation;
    if (attestation.subject != c.key.address() || !m_asked.contains(attestation.fire)) {
        report.dropped.push_back({from, DropReason::unsolicited, {}});
        return;
    }
    if (attestation.attester == c.key.address() || !chain::verify(attestation, c.genesis)) {
        report.dropped.push_back({from, DropReason::invalid_attestation, {}});
        return;
    }
    auto& kept = m_kept[{attestation.fire, attestation.attester}];
    if (attestation.time_ms >= kept.time_ms)
        kept = attestation;
}

} // namespace swarm::sync
