#pragma once
// The Foxglove WebSocket protocol (foxglove.websocket.v1), the server's side, without a socket:
// what swarm-monitor foxglove says to a client (serverInfo, advertise, messageData frames,
// status) and what it makes of what a client says (subscribe, unsubscribe).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::monitor {

inline constexpr const char* foxglove_subprotocol = "foxglove.websocket.v1";

struct FoxgloveChannel {
    std::uint32_t id = 0;
    std::string topic;    ///< as Foxglove lists it: /swarm/tick
    std::string encoding; ///< of its messages: cdr, json
    std::string schema_name, schema_encoding, schema;
};

std::string server_info(const std::string& name, const std::string& session);
std::string advertise(const std::vector<FoxgloveChannel>& channels);
/// A status message: level 0 info, 1 warning, 2 error.
std::string status(int level, const std::string& message);
/// The binary frame of one message: opcode 1, the subscription, the log time (ns), the payload.
std::string message_data(std::uint32_t subscription, std::uint64_t log_ns, const std::string& payload);

/// Which client subscribed to which channel under which id.
class FoxgloveSubscriptions {
public:
    using Client = std::uint64_t;
    /// A client's text message; the reason it was refused (for a status message), or nothing.
    std::optional<std::string> on_text(Client client, const std::string& text,
                                       const std::vector<FoxgloveChannel>& channels);
    void forget(Client client);
    /// (client, subscription id) of everyone subscribed to `channel`.
    std::vector<std::pair<Client, std::uint32_t>> of(std::uint32_t channel) const;

private:
    std::map<Client, std::map<std::uint32_t, std::uint32_t>> m_subscriptions; ///< client -> id -> channel
};

} // namespace swarm::monitor
