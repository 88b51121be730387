#include "node/dds/lockstep_barrier.hpp"

namespace swarm::node {

LockstepBarrier::LockstepBarrier(RobotId self, double give_up_after_s)
    : m_self(self), m_give_up_after_s(give_up_after_s)
{
}

void LockstepBarrier::arrived(sync::ChainMessage message)
{
    auto& held = m_held[{message.tick, message.sender}];
    held.push_back(std::move(message));
}

std::vector<RobotId> LockstepBarrier::missing(const TickAnnouncement& announced) const
{
    std::vector<RobotId> missing;
    if (announced.tick == 0)
        return missing;
    for (const auto& c : announced.chain_counts) {
        if (c.receiver != m_self)
            continue;
        const auto it = m_held.find({announced.tick - 1, c.sender});
        if ((it == m_held.end() ? 0 : it->second.size()) < c.count)
            missing.push_back(c.sender);
    }
    return missing;
}

LockstepBarrier::Verdict LockstepBarrier::check(const TickAnnouncement& announced, double now_s)
{
    auto missing_now = missing(announced);
    if (missing_now.empty())
        return {true, {}};
    if (!m_waiting_since || m_waiting_since->first != announced.tick)
        m_waiting_since = {announced.tick, now_s};
    if (now_s - m_waiting_since->second < m_give_up_after_s)
        return {false, {}};
    return {true, std::move(missing_now)};
}

std::vector<sync::ChainMessage> LockstepBarrier::take_sent_before(Tick k)
{
    std::vector<sync::ChainMessage> taken;
    for (auto it = m_held.begin(); it != m_held.end() && it->first.first < k;) {
        for (auto& m : it->second)
            taken.push_back(std::move(m));
        it = m_held.erase(it);
    }
    return taken;
}

std::size_t LockstepBarrier::held() const
{
    std::size_t n = 0;
    for (const auto& [key, messages] : m_held)
        n += messages.size();
    return n;
}

} // namespace swarm::node
