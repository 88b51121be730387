#include "node/trigger/ready_hold.hpp"

#include "node/chain/encoding.hpp"
#include "node/chain/hash.hpp"

#include <algorithm>

namespace swarm::trigger {

namespace {

constexpr std::string_view digest_tag = "swarmswitch/ready-state";

bool contains(const std::vector<chain::Address>& list, const chain::Address& a)
{
    return std::find(list.begin(), list.end(), a) != list.end();
}

std::vector<chain::Address> sorted(std::vector<chain::Address> list)
{
    std::sort(list.begin(), list.end());
    return list;
}

} // namespace

std::optional<ReadyState> ready_state_of(const chain::ChainState& head)
{
    const auto fire = head.contract().counted_fire();
    if (!fire || !fire->ready)
        return std::nullopt;
    return ReadyState{fire->id, fire->location, sorted(fire->r_sync), sorted(fire->extinguishers)};
}

chain::Hash digest(const ReadyState& state)
{
    chain::Encoder out;
    out.u32(state.fire);
    out.i32(state.location.x_mm);
    out.i32(state.location.y_mm);
    for (const auto* list : {&state.r_sync, &state.extinguishers}) {
        out.count(list->size());
        for (const auto& a : *list)
            out.fixed(a);
    }
    return chain::tagged_hash(digest_tag, out.data());
}

bool ReadyHold::contradicts(const chain::ChainState& head, const ReadyState& state)
{
    const auto fire = head.contract().counted_fire();
    if (!fire)
        return false; // a chain that has not heard of the fire yet: its report waits in a pool
    if (fire->location != state.location)
        return true;
    if (fire->ready)
        return ready_state_of(head) != state;
    for (const auto& a : fire->arrivals)
        if (!contains(state.r_sync, a))
            return true;
    if (fire->async_switched())
        for (const auto& a : state.r_sync)
            if (!contains(fire->r_async, a))
                return true;
    return false;
}

chain::TimestampMs ReadyHold::since(const chain::Hash& d, chain::TimestampMs ts, chain::TimestampMs now_ms)
{
    for (auto& seen : m_seen)
        if (seen.digest == d) {
            const bool sibling =
                ts < seen.since_ms && seen.since_ms - ts <= m_sibling_ms && now_ms <= seen.first_ms + m_sibling_ms;
            if (sibling)
                seen.since_ms = ts;
            return seen.since_ms;
        }
    m_seen.push_back({d, ts, now_ms});
    return ts;
}

const std::optional<ReadyHold::Held>& ReadyHold::step(const chain::BlockTree& head, chain::TimestampMs now_ms)
{
    const auto& state = head.head_state();
    if (auto ready = ready_state_of(state)) {
        const auto fire = state.contract().fire(ready->fire);
        Held now;
        now.digest = digest(*ready);
        now.since_ms = since(now.digest, fire->ready->timestamp_ms, now_ms);
        now.number = fire->ready->number;
        now.state = std::move(*ready);
        m_held = std::move(now);
    } else if (m_held && contradicts(state, m_held->state)) {
        m_held.reset();
    } else if (m_held) {
        m_held->number.reset();
    }
    return m_held;
}

} // namespace swarm::trigger
