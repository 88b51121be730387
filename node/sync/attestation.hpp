#pragma once
// Attestation (issue 13's defence against a false arrival): a robot that reached a fire asks its
// neighbours to attest that they see it; a neighbour whose range-and-bearing sensor does answers
// with a signed attestation of where it sees it; the asker keeps the newest of each attester.
#include "node/sync/attestation_messages.hpp"
#include "node/sync/protocol.hpp"
#include "node/sync/step_report.hpp"

#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace swarm::sync {

class Attestations {
public:
    void on(StepContext& c, RobotId from, const AttestationRequest& m, StepReport& report);
    void on(StepContext& c, RobotId from, const AttestationAnswer& m, StepReport& report);

    /// After the inbox: the round asked for by request(), to every neighbour.
    void send_requests(StepContext& c);

    /// Where this robot's sensor sees each neighbour during the coming step (SyncNode::see).
    void see(std::map<RobotId, chain::Location> sightings) { m_sightings = std::move(sightings); }
    /// Asks every neighbour, in the next step, to attest this robot at `fire`.
    void request(chain::FireId fire) { m_wanted = fire; }
    /// The answers kept for `fire`, taken at `since` or later, in attester order.
    std::vector<chain::Attestation> attestations(chain::FireId fire, chain::TimestampMs since) const;

private:
    std::map<RobotId, chain::Location> m_sightings; // this step's, by neighbour
    std::optional<chain::FireId> m_wanted;          // asked for in the next step
    std::set<chain::FireId> m_asked;                // answers are taken for these fires only
    std::map<std::pair<chain::FireId, chain::Address>, chain::Attestation> m_kept; // by fire, attester
};

} // namespace swarm::sync
