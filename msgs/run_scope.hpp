#pragma once
// Which run a DDS participant belongs to (no Fast DDS types: the run layer names a run's scope
// without seeing DDS).
#include <string>
#include <vector>

namespace swarm::dds {

/// The run a participant belongs to. Its id, in every partition of the participant
/// ("swarm/<id>", "swarm/<id>/robot/K"), keeps the endpoints of two runs from ever matching,
/// even on one domain; a domain of its own keeps them from discovering each other at all.
struct RunScope {
    int domain = 0;
    std::string id;
    /// This host's address for DDS traffic, and every host's, where unicast discovery looks for
    /// the run's participants. One host (the default): loopback, with shared memory beside UDP.
    /// A swarm spread over hosts (issue 11): the host's address, UDP only (shared memory
    /// reaches no other host).
    std::string interface = loopback;
    std::vector<std::string> peers; ///< empty: {interface}
    /// The Fast DDS XML file of the transports (config/dds/, dds.profile), whose participant
    /// profile is named as the file is; empty: shared memory plus UDP, built in code (tests).
    std::string profile_file;
    bool statistics = false; ///< Fast DDS statistics topics (dds.statistics)
    /// DDS Security (dds.security): the folder of the run's CA, governance, certificates and
    /// permissions (launch/security.sh); empty: no security.
    std::string security_dir;
    /// dds.discovery: server: the world's participant (id 0, its ports known from the domain) is
    /// the run's discovery server, named by the run id; every other participant is its client.
    bool discovery_server = false;
    /// Where the clients find it, and where the world (which takes no --discovery-server) listens:
    /// `--discovery-server ADDR[:PORT]` on another host; empty: this host's interface.
    std::string server_address;
    int server_port_given = 0; ///< 0: server_port()
    static constexpr const char* loopback = "127.0.0.1";
    bool spread() const { return interface != loopback; }
    /// The discovery server's metatraffic port: the world's, which the domain alone gives.
    int server_port() const { return server_port_given != 0 ? server_port_given : 7400 + 250 * domain + 10; }
    const std::string& server_host() const { return server_address.empty() ? interface : server_address; }
};

} // namespace swarm::dds
