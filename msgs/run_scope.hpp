#pragma once
// Which run a DDS participant belongs to (no Fast DDS types: the run layer names a run's scope
// without seeing DDS).
#include <string>

namespace swarm::dds {

/// The run a participant belongs to. Its id, in every partition of the participant
/// ("swarm/<id>", "swarm/<id>/robot/K"), keeps the endpoints of two runs from ever matching,
/// even on one domain; a domain of its own keeps them from discovering each other at all.
struct RunScope {
    int domain = 0;
    std::string id;
};

} // namespace swarm::dds
