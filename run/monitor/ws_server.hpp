#pragma once
// A WebSocket server on the loopback for swarm-monitor foxglove: websocketpp (Debian's
// libwebsocketpp-dev, the library Foxglove's own C++ server is built on) behind plain types. Its
// 0.8.2 headers compile only as C++17, so they stay inside ws_server.cpp, a target of its own.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace swarm::monitor {

class WsServer {
public:
    using Client = std::uint64_t;
    /// Called on the server's own thread.
    struct Handlers {
        std::function<void(Client)> opened;
        std::function<void(Client)> closed;
        std::function<void(Client, const std::string&)> text;
    };
    /// Listens on 127.0.0.1:`port` (0: a free one) for clients that ask for `subprotocol`;
    /// throws std::runtime_error when it cannot.
    WsServer(std::uint16_t port, std::string subprotocol, Handlers handlers);
    ~WsServer(); ///< closes every connection and joins the thread
    WsServer(const WsServer&) = delete;
    WsServer& operator=(const WsServer&) = delete;
    std::uint16_t port() const;
    /// From any thread: queued to the server's thread, dropped when the client has gone.
    void send_text(Client client, std::string text);
    void send_binary(Client client, std::string bytes);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace swarm::monitor
