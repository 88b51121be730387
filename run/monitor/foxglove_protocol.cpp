#include "run/monitor/foxglove_protocol.hpp"

#include "common/json.hpp"

#include <algorithm>

namespace swarm::monitor {

std::string server_info(const std::string& name, const std::string& session)
{
    JsonWriter w;
    w.begin_object().key("op").value("serverInfo").key("name").value(name);
    w.key("capabilities").begin_array().end_array();
    w.key("supportedEncodings").begin_array().end_array();
    w.key("metadata").begin_object().end_object();
    w.key("sessionId").value(session).end_object();
    return w.str();
}

std::string advertise(const std::vector<FoxgloveChannel>& channels)
{
    JsonWriter w;
    w.begin_object().key("op").value("advertise").key("channels").begin_array();
    for (const auto& c : channels) {
        w.begin_object().key("id").value(static_cast<std::uint64_t>(c.id)).key("topic").value(c.topic);
        w.key("encoding").value(c.encoding).key("schemaName").value(c.schema_name);
        w.key("schema").value(c.schema).key("schemaEncoding").value(c.schema_encoding).end_object();
    }
    w.end_array().end_object();
    return w.str();
}

std::string status(int level, const std::string& message)
{
    JsonWriter w;
    w.begin_object().key("op").value("status").key("level").value(level).key("message").value(message).end_object();
    return w.str();
}

std::string message_data(std::uint32_t subscription, std::uint64_t log_ns, const std::string& payload)
{
    std::string frame(1 + 4 + 8, '\0');
    frame[0] = 0x01;
    for (int i = 0; i < 4; ++i)
        frame[1 + i] = static_cast<char>(subscription >> (8 * i) & 0xff);
    for (int i = 0; i < 8; ++i)
        frame[5 + i] = static_cast<char>(log_ns >> (8 * i) & 0xff);
    return frame + payload;
}

std::optional<std::string> FoxgloveSubscriptions::on_text(Client client, const std::string& text,
                                                          const std::vector<FoxgloveChannel>& channels)
{
    JsonValue v;
    try {
        v = parse_json(text);
    } catch (const JsonError& e) {
        return std::string("not JSON: ") + e.what();
    }
    const JsonValue* op = v.find("op");
    if (op == nullptr || op->kind != JsonValue::Kind::string)
        return std::string("a message needs \"op\"");
    const auto is_id = [](const JsonValue* x) {
        return x != nullptr && x->kind == JsonValue::Kind::integer && x->integer >= 0 && x->integer <= UINT32_MAX;
    };
    auto& mine = m_subscriptions[client];
    if (op->string == "subscribe") {
        const JsonValue* subs = v.find("subscriptions");
        if (subs == nullptr || subs->kind != JsonValue::Kind::array)
            return std::string("subscribe needs \"subscriptions\"");
        for (const auto& s : subs->array) {
            const JsonValue* id = s.find("id");
            const JsonValue* channel = s.find("channelId");
            if (!is_id(id) || !is_id(channel))
                return std::string("a subscription needs \"id\" and \"channelId\"");
            const auto channel_id = static_cast<std::uint32_t>(channel->integer);
            if (std::none_of(channels.begin(), channels.end(), [&](const auto& c) { return c.id == channel_id; }))
                return "no channel " + std::to_string(channel_id);
            mine[static_cast<std::uint32_t>(id->integer)] = channel_id;
        }
        return std::nullopt;
    }
    if (op->string == "unsubscribe") {
        const JsonValue* ids = v.find("subscriptionIds");
        if (ids == nullptr || ids->kind != JsonValue::Kind::array)
            return std::string("unsubscribe needs \"subscriptionIds\"");
        for (const auto& id : ids->array)
            if (is_id(&id))
                mine.erase(static_cast<std::uint32_t>(id.integer));
        return std::nullopt;
    }
    return "op " + op->string + " is not one this server offers";
}

void FoxgloveSubscriptions::forget(Client client) { m_subscriptions.erase(client); }

std::vector<std::pair<FoxgloveSubscriptions::Client, std::uint32_t>>
FoxgloveSubscriptions::of(std::uint32_t channel) const
{
    std::vector<std::pair<Client, std::uint32_t>> out;
    for (const auto& [client, subs] : m_subscriptions)
        for (const auto& [id, c] : subs)
            if (c == channel)
                out.emplace_back(client, id);
    return out;
}

} // namespace swarm::monitor
