#include "node/robot/event_log.hpp"

#include <sstream>

namespace swarm::robot {

namespace {

std::string_view call_name(const chain::Call& call)
{
    switch (call.index()) {
    case 0: return "report_fire";
    case 1: return "confirm_fire";
    default: return "confirm_arrival";
    }
}

void string_list(std::ostringstream& out, const char* key, const std::vector<std::string>& items)
{
    if (items.empty())
        return;
    out << ",\"" << key << "\":[";
    for (std::size_t i = 0; i < items.size(); ++i)
        out << (i ? "," : "") << "\"" << items[i] << "\"";
    out << "]";
}

} // namespace

std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& r, const RobotEvents& robot)
{
    if (r.messages_in == 0 && r.messages_out == 0 && r.head_changes.empty() && r.sealed.empty() && r.sent.empty() &&
        r.dropped.empty() && robot.empty())
        return {};
    std::ostringstream out;
    out << "{\"tick\":" << tick << ",\"t_ms\":" << now_ms << ",\"in\":" << r.messages_in << ",\"out\":" << r.messages_out;
    if (!r.head_changes.empty()) {
        out << ",\"head\":[";
        for (std::size_t i = 0; i < r.head_changes.size(); ++i) {
            const auto& h = r.head_changes[i];
            out << (i ? "," : "") << "{\"hash\":\"" << chain::to_hex(h.head) << "\",\"height\":" << h.height
                << ",\"reorg\":" << (h.reorg ? "true" : "false") << "}";
        }
        out << "]";
    }
    if (!r.sealed.empty()) {
        out << ",\"sealed\":[";
        for (std::size_t i = 0; i < r.sealed.size(); ++i)
            out << (i ? "," : "") << "\"" << chain::to_hex(r.sealed[i]) << "\"";
        out << "]";
    }
    if (!r.sent.empty()) {
        out << ",\"tx\":[";
        for (std::size_t i = 0; i < r.sent.size(); ++i)
            out << (i ? "," : "") << "{\"nonce\":" << r.sent[i].nonce << ",\"call\":\"" << call_name(r.sent[i].call)
                << "\"}";
        out << "]";
    }
    if (!r.dropped.empty()) {
        out << ",\"dropped\":[";
        for (std::size_t i = 0; i < r.dropped.size(); ++i) {
            const auto& d = r.dropped[i];
            out << (i ? "," : "") << "{\"from\":" << d.sender << ",\"reason\":\"" << sync::to_string(d.reason)
                << "\",\"detail\":\"" << d.detail << "\"}";
        }
        out << "]";
    }
    string_list(out, "request", robot.requests);
    string_list(out, "glbs", robot.glbs);
    string_list(out, "glbs_lost", robot.glbs_lost);
    if (robot.ready_ms)
        out << ",\"ready_ms\":" << *robot.ready_ms;
    if (robot.trigger_ms)
        out << ",\"trigger_ms\":" << *robot.trigger_ms;
    if (robot.behaviour)
        out << ",\"behaviour\":\"" << to_string(*robot.behaviour) << "\"";
    if (robot.water)
        out << ",\"water\":\"" << (*robot.water ? "on" : "off") << "\"";
    out << "}";
    return out.str();
}

std::string final_line(Tick tick, const chain::BlockTree& tree)
{
    std::ostringstream out;
    out << "{\"tick\":" << tick << ",\"final\":{\"height\":" << tree.height() << ",\"head\":\""
        << chain::to_hex(tree.head_hash()) << "\"}}";
    return out.str();
}

} // namespace swarm::robot
