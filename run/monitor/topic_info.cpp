#include "run/monitor/topic_info.hpp"

#include <algorithm>
#include <cstdio>

namespace swarm::monitor {

namespace {

std::string duration_text(const std::optional<double>& s)
{
    if (!s)
        return "Infinite";
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.0f nanoseconds", *s * 1e9);
    return buf;
}

} // namespace

std::string topic_info_text(const TopicInfo& info, bool verbose)
{
    auto endpoints = info.endpoints;
    std::stable_sort(endpoints.begin(), endpoints.end(),
                     [](const EndpointInfo& a, const EndpointInfo& b) { return a.writer > b.writer; });
    const auto writers = static_cast<std::size_t>(
        std::count_if(endpoints.begin(), endpoints.end(), [](const EndpointInfo& e) { return e.writer; }));
    std::string out = "Type: " + info.type + "\n";
    const auto endpoint = [&](const EndpointInfo& e) {
        std::string partitions;
        for (const auto& p : e.partitions)
            partitions += (partitions.empty() ? "" : " ") + p;
        out +=
            "Participant name: " + (e.participant.empty() ? std::string("(not yet discovered)") : e.participant) + "\n";
        out += "Topic type: " + info.type + "\n";
        out += std::string("Endpoint type: ") + (e.writer ? "PUBLISHER" : "SUBSCRIPTION") + "\n";
        out += "GID: " + e.gid + "\n";
        out += "Partitions: " + (partitions.empty() ? std::string("-") : partitions) + "\n";
        out += "QoS profile:\n";
        out += "  Reliability: " + e.reliability + "\n";
        out += "  History (Depth): UNKNOWN\n"; // DDS discovery does not carry it, as ros2 says too
        out += "  Durability: " + e.durability + "\n";
        out += "  Lifespan: " + duration_text(e.lifespan_s) + "\n";
        out += "  Deadline: " + duration_text(e.deadline_s) + "\n";
        out += "  Liveliness: " + e.liveliness + "\n";
        out += "  Liveliness lease duration: " + duration_text(e.lease_s) + "\n\n";
    };
    out += "Publisher count: " + std::to_string(writers) + "\n";
    if (verbose) {
        out += "\n";
        for (std::size_t i = 0; i < writers; ++i)
            endpoint(endpoints[i]);
    }
    out += "Subscription count: " + std::to_string(endpoints.size() - writers) + "\n";
    if (verbose) {
        out += endpoints.size() > writers ? "\n" : "";
        for (std::size_t i = writers; i < endpoints.size(); ++i)
            endpoint(endpoints[i]);
    }
    return out;
}

} // namespace swarm::monitor
