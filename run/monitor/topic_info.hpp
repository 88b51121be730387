#pragma once
// swarm-monitor info TOPIC [-v]: a topic's type and endpoints, laid out as `ros2 topic info -v`
// lays them out, with the QoS every endpoint announced in discovery.
#include <optional>
#include <string>
#include <vector>

namespace swarm::monitor {

struct EndpointInfo {
    bool writer = false;
    std::string gid;         ///< its GUID
    std::string participant; ///< its participant's name; empty until that participant is discovered
    std::vector<std::string> partitions;
    std::string reliability, durability, liveliness;       ///< RELIABLE, VOLATILE, AUTOMATIC, ...
    std::optional<double> lease_s, deadline_s, lifespan_s; ///< nothing: infinite
};

struct TopicInfo {
    std::string topic, type;
    std::vector<EndpointInfo> endpoints; ///< writers and readers, in any order
};

/// The report: type and counts; with `verbose`, every endpoint, writers first.
std::string topic_info_text(const TopicInfo& info, bool verbose);

} // namespace swarm::monitor
