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

std::string hash_or_null(const std::optional<chain::Hash>& hash)
{
    return hash ? "\"" + chain::to_hex(*hash) + "\"" : std::string("null");
}

void address_list(std::ostringstream& out, const char* key, const std::vector<chain::Address>& items)
{
    out << ",\"" << key << "\":[";
    for (std::size_t i = 0; i < items.size(); ++i)
        out << (i ? "," : "") << "\"" << chain::to_hex(items[i]) << "\"";
    out << "]";
}

} // namespace

std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& r, const RobotEvents& robot)
{
    if (r.messages_in == 0 && r.messages_out == 0 && r.head_changes.empty() && r.sealed.empty() && r.sent.empty() &&
        r.dropped.empty() && r.reverted.empty() && robot.empty())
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
    if (!r.reverted.empty()) {
        out << ",\"reverted\":[";
        for (std::size_t i = 0; i < r.reverted.size(); ++i) {
            const auto& v = r.reverted[i];
            out << (i ? "," : "") << "{\"nonce\":" << v.nonce << ",\"call\":\"" << call_name(v.call)
                << "\",\"reason\":\"" << chain::to_string(v.reason) << "\"}";
        }
        out << "]";
    }
    if (!robot.network.empty())
        out << ",\"net\":{\"lost\":" << robot.network.lost << ",\"cut\":" << robot.network.cut
            << ",\"overflow\":" << robot.network.overflow << "}";
    string_list(out, "request", robot.requests);
    string_list(out, "glbs", robot.glbs);
    string_list(out, "glbs_lost", robot.glbs_lost);
    if (robot.switch_block)
        out << ",\"switch_block\":" << hash_or_null(*robot.switch_block);
    if (robot.ready_block)
        out << ",\"ready_block\":" << hash_or_null(*robot.ready_block);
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

std::string final_line(Tick tick, const sync::SyncNode& chain)
{
    const auto& tree = chain.tree();
    std::ostringstream out;
    out << "{\"tick\":" << tick << ",\"final\":{\"height\":" << tree.height() << ",\"head\":\""
        << chain::to_hex(tree.head_hash()) << "\",\"td\":" << tree.total_difficulty() << ",\"address\":\""
        << chain::to_hex(chain.address()) << "\",\"fire\":";
    const auto head = head_glbs_blocks(tree);
    const auto fire = tree.head_state().contract().fire(0);
    if (!fire) {
        out << "null}}";
        return out.str();
    }
    out << "{\"switch_block\":" << hash_or_null(head.switch_block) << ",\"ready_block\":" << hash_or_null(head.ready_block);
    out << ",\"ready_ms\":";
    if (fire->ready)
        out << fire->ready->timestamp_ms;
    else
        out << "null";
    out << ",\"trigger_ms\":";
    if (fire->trigger_time_ms)
        out << *fire->trigger_time_ms;
    else
        out << "null";
    address_list(out, "r_async", fire->r_async);
    address_list(out, "r_sync", fire->r_sync);
    address_list(out, "extinguishers", fire->extinguishers);
    out << "}}}";
    return out.str();
}

GlbsBlocks head_glbs_blocks(const chain::BlockTree& tree)
{
    GlbsBlocks out;
    // The scenario acts on the first fire (docs/decisions.md); its blocks are on the head's
    // canonical chain at the numbers the contract stamped.
    const auto fire = tree.head_state().contract().fire(0);
    if (fire && fire->switched)
        out.switch_block = tree.canonical(fire->switched->number);
    if (fire && fire->ready)
        out.ready_block = tree.canonical(fire->ready->number);
    return out;
}

} // namespace swarm::robot
