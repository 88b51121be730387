#include "node/sync/step_report.hpp"

namespace swarm::sync {

std::string_view to_string(DropReason r)
{
    switch (r) {
    case DropReason::not_linked: return "not_linked";
    case DropReason::misaddressed: return "misaddressed";
    case DropReason::unknown_sender: return "unknown_sender";
    case DropReason::flood: return "flood";
    case DropReason::invalid_block: return "invalid_block";
    case DropReason::invalid_transaction: return "invalid_transaction";
    case DropReason::unsolicited: return "unsolicited";
    case DropReason::invalid_attestation: return "invalid_attestation";
    case DropReason::invalid_countdown: return "invalid_countdown";
    }
    return "unknown";
}

} // namespace swarm::sync
