#include "run/monitor/ws_server.hpp"

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace swarm::monitor {

using Server = websocketpp::server<websocketpp::config::asio>;

struct WsServer::Impl {
    Server server;
    std::string subprotocol;
    Handlers handlers;
    std::mutex mutex;
    std::map<Client, websocketpp::connection_hdl> clients;
    std::map<const void*, Client> ids; ///< by connection
    Client next = 1;
    std::uint16_t port = 0;
    std::thread thread;

    /// The connection's client id, or nothing for one not open (any more); `forget`: it closed.
    std::optional<Client> id_of(const websocketpp::connection_hdl& hdl, bool forget)
    {
        std::lock_guard lock(mutex);
        const auto it = ids.find(hdl.lock().get());
        if (it == ids.end())
            return std::nullopt;
        const Client id = it->second;
        if (forget) {
            ids.erase(it);
            clients.erase(id);
        }
        return id;
    }

    void send(Client client, std::string payload, websocketpp::frame::opcode::value opcode)
    {
        asio::post(server.get_io_service(), [this, client, payload = std::move(payload), opcode] {
            websocketpp::connection_hdl hdl;
            {
                std::lock_guard lock(mutex);
                const auto it = clients.find(client);
                if (it == clients.end())
                    return;
                hdl = it->second;
            }
            websocketpp::lib::error_code error;
            server.send(hdl, payload, opcode, error); // a client that has gone: nothing to do
        });
    }
};

WsServer::WsServer(std::uint16_t port, std::string subprotocol, Handlers handlers) : m_impl(std::make_unique<Impl>())
{
    auto& s = m_impl->server;
    m_impl->subprotocol = std::move(subprotocol);
    m_impl->handlers = std::move(handlers);
    s.clear_access_channels(websocketpp::log::alevel::all);
    s.clear_error_channels(websocketpp::log::elevel::all);
    s.init_asio();
    s.set_reuse_addr(true);
    s.set_validate_handler([this](websocketpp::connection_hdl hdl) {
        const auto connection = m_impl->server.get_con_from_hdl(hdl);
        const auto& asked = connection->get_requested_subprotocols();
        if (std::find(asked.begin(), asked.end(), m_impl->subprotocol) == asked.end())
            return false;
        connection->select_subprotocol(m_impl->subprotocol);
        return true;
    });
    s.set_open_handler([this](websocketpp::connection_hdl hdl) {
        Client id = 0;
        {
            std::lock_guard lock(m_impl->mutex);
            id = m_impl->next++;
            m_impl->clients[id] = hdl;
            m_impl->ids[hdl.lock().get()] = id;
        }
        if (m_impl->handlers.opened)
            m_impl->handlers.opened(id);
    });
    s.set_close_handler([this](websocketpp::connection_hdl hdl) {
        const auto id = m_impl->id_of(hdl, true);
        if (id && m_impl->handlers.closed)
            m_impl->handlers.closed(*id);
    });
    s.set_message_handler([this](websocketpp::connection_hdl hdl, Server::message_ptr message) {
        const auto id = m_impl->id_of(hdl, false);
        if (id && message->get_opcode() == websocketpp::frame::opcode::text && m_impl->handlers.text)
            m_impl->handlers.text(*id, message->get_payload());
    });
    websocketpp::lib::error_code error;
    s.listen(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), error);
    if (error)
        throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + error.message());
    s.start_accept(error);
    if (error)
        throw std::runtime_error("cannot accept on 127.0.0.1:" + std::to_string(port) + ": " + error.message());
    asio::error_code local;
    m_impl->port = s.get_local_endpoint(local).port();
    m_impl->thread = std::thread([this] { m_impl->server.run(); });
}

WsServer::~WsServer()
{
    asio::post(m_impl->server.get_io_service(), [this] {
        websocketpp::lib::error_code error;
        m_impl->server.stop_listening(error);
        std::map<Client, websocketpp::connection_hdl> clients;
        {
            std::lock_guard lock(m_impl->mutex);
            clients = m_impl->clients;
        }
        for (const auto& [id, hdl] : clients)
            m_impl->server.close(hdl, websocketpp::close::status::going_away, "swarm-monitor is leaving", error);
    });
    // The server's run() returns once the listener and every connection are closed.
    m_impl->thread.join();
}

std::uint16_t WsServer::port() const { return m_impl->port; }

void WsServer::send_text(Client client, std::string text)
{
    m_impl->send(client, std::move(text), websocketpp::frame::opcode::text);
}

void WsServer::send_binary(Client client, std::string bytes)
{
    m_impl->send(client, std::move(bytes), websocketpp::frame::opcode::binary);
}

} // namespace swarm::monitor
