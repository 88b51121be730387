#include "node/sync/sync_node.hpp"

#include <type_traits>
#include <variant>

namespace swarm::sync {

SyncNode::SyncNode(const chain::Genesis& genesis, RobotId self, std::size_t robots, chain::KeyPair key, Rng rng,
                   SyncParams params)
    : m_genesis(genesis), m_key(std::move(key)), m_peers(self, robots, params),
      m_sync(genesis, m_key.address(), robots, rng, params)
{
}

std::vector<ChainMessage> SyncNode::step(Tick tick, chain::TimestampMs now, const std::vector<RobotId>& neighbours,
                                         std::vector<ChainMessage> inbox, StepReport& report)
{
    report = StepReport{};
    report.messages_in = inbox.size();
    m_countdowns.clear();
    m_peers.begin(tick, neighbours);
    StepContext c{m_genesis, m_key, m_peers, now};

    for (const ChainMessage* msg : m_peers.admit(inbox, report.dropped))
        dispatch(c, *msg, report);
    m_sync.after_inbox(c, report);
    m_attestations.send_requests(c);
    m_sync.seal_and_beacon(c, report);

    auto out = m_peers.end();
    report.messages_out = out.size();
    return out;
}

void SyncNode::dispatch(StepContext& c, const ChainMessage& msg, StepReport& report)
{
    std::visit(
        [&](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (is_kind_of<M, ChainSyncMessages>)
                m_sync.on(c, msg.sender, m, report);
            else if constexpr (is_kind_of<M, AttestationMessages>)
                m_attestations.on(c, msg.sender, m, report);
            else {
                static_assert(is_kind_of<M, CountdownMessages>, "a message kind that no protocol owns");
                m_countdowns.on(c, msg.sender, m, report);
            }
        },
        msg.payload);
}

std::vector<ChainMessage> SyncNode::tell_neighbours(Countdown countdown)
{
    sign(countdown, m_genesis.chain_id, m_key);
    return tell_neighbours(Payload{std::move(countdown)});
}

} // namespace swarm::sync
