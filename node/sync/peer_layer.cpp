#include "node/sync/peer_layer.hpp"

#include <algorithm>
#include <string>
#include <tuple>

namespace swarm::sync {

PeerLayer::PeerLayer(RobotId self, std::size_t robots, PeerParams params)
    : m_self(self), m_robots(robots), m_params(params), m_known(robots, KnownSet(params.known_per_peer))
{
}

void PeerLayer::begin(Tick tick, const std::vector<RobotId>& neighbours)
{
    m_tick = tick;
    // The caller promises sorted ids of robots other than this one; a wrong list must not make
    // the node address itself or a robot that does not exist.
    m_neighbours.clear();
    for (const RobotId n : neighbours)
        if (n != m_self && n < m_robots)
            m_neighbours.push_back(n);
    std::sort(m_neighbours.begin(), m_neighbours.end());
    m_neighbours.erase(std::unique(m_neighbours.begin(), m_neighbours.end()), m_neighbours.end());

    // This tick's set joins the history first: in realtime mode a message may be stamped with
    // the receiver's current tick, and is then checked against the latest link mask.
    m_history.emplace_back(tick, m_neighbours);
    while (m_history.size() > 1 && tick - m_history.front().first > m_params.link_history)
        m_history.pop_front();
}

std::vector<const ChainMessage*> PeerLayer::admit(const std::vector<ChainMessage>& inbox,
                                                  std::vector<StepReport::Rejected>& dropped) const
{
    // The rest of the key after (sender, seq) only orders duplicated pairs, which an honest
    // sender never produces, independently of the delivery order: down to the payload's content,
    // since two such messages may differ in nothing else (found by test/fuzz/sync_node).
    // Pointers are sorted, not the messages.
    std::vector<const ChainMessage*> order;
    order.reserve(inbox.size());
    for (const ChainMessage& msg : inbox)
        order.push_back(&msg);
    std::sort(order.begin(), order.end(), [](const ChainMessage* a, const ChainMessage* b) {
        const auto ka = std::tuple(a->sender, a->seq, a->receiver, a->tick, a->payload.index());
        const auto kb = std::tuple(b->sender, b->seq, b->receiver, b->tick, b->payload.index());
        if (ka != kb)
            return ka < kb;
        return content(a->payload) < content(b->payload);
    });
    std::vector<const ChainMessage*> admitted;
    admitted.reserve(order.size());
    std::map<RobotId, std::size_t> per_sender;
    for (const ChainMessage* msg : order) {
        const auto reason = refuse(*msg, per_sender);
        if (!reason) {
            admitted.push_back(msg);
            continue;
        }
        std::string detail;
        switch (*reason) {
        case DropReason::misaddressed: detail = "receiver " + std::to_string(msg->receiver); break;
        case DropReason::not_linked: detail = "tick " + std::to_string(msg->tick); break;
        case DropReason::flood: detail = "over " + std::to_string(m_params.max_inbox_per_peer); break;
        default: break;
        }
        dropped.push_back({msg->sender, *reason, std::move(detail)});
    }
    return admitted;
}

std::optional<DropReason> PeerLayer::refuse(const ChainMessage& msg, std::map<RobotId, std::size_t>& per_sender) const
{
    if (msg.receiver != m_self || msg.sender == m_self)
        return DropReason::misaddressed;
    if (msg.sender >= m_robots)
        return DropReason::unknown_sender;
    // The delivery rule (docs/network.md): only a robot linked to us during the tick it sent in
    // may talk to us; anything else is a stale, replayed or forged message.
    if (!linked_at(msg.sender, msg.tick))
        return DropReason::not_linked;
    if (++per_sender[msg.sender] > m_params.max_inbox_per_peer)
        return DropReason::flood;
    return std::nullopt;
}

bool PeerLayer::linked_at(RobotId peer, Tick tick) const
{
    for (auto it = m_history.rbegin(); it != m_history.rend(); ++it)
        if (it->first == tick)
            return std::binary_search(it->second.begin(), it->second.end(), peer);
    return false;
}

bool PeerLayer::is_neighbour(RobotId peer) const
{
    return std::binary_search(m_neighbours.begin(), m_neighbours.end(), peer);
}

bool PeerLayer::met(RobotId peer) const
{
    return is_neighbour(peer) && !std::binary_search(m_previous.begin(), m_previous.end(), peer);
}

void PeerLayer::send(RobotId to, Payload payload)
{
    if (is_neighbour(to))
        m_outbox[to].push_back(std::move(payload));
}

std::vector<ChainMessage> PeerLayer::end()
{
    m_previous = m_neighbours;
    std::vector<ChainMessage> out;
    for (auto& [to, payloads] : m_outbox)
        for (auto& payload : payloads)
            out.push_back(ChainMessage{m_self, to, m_tick, m_seq++, std::move(payload)});
    m_outbox.clear();
    return out;
}

std::vector<ChainMessage> PeerLayer::tell_neighbours(const Payload& payload)
{
    std::vector<ChainMessage> out;
    for (const RobotId n : m_neighbours)
        out.push_back(ChainMessage{m_self, n, m_tick, m_seq++, payload});
    return out;
}

} // namespace swarm::sync
