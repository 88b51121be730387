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
    ReadyState state{fire->id, fire->location, sorted(fire->r_sync), sorted(fire->extinguishers)};
    for (std::size_t i = 0; i < fire->r_sync.size() && i < fire->arrived_ms.size(); ++i)
        state.since_ms = std::max(state.since_ms, fire->arrived_ms[i]);
    state.delay_ms = fire->delay_ms;
    return state;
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
    out.u64(state.since_ms);
    if (state.delay_ms) // none but under auto: the other states keep their digests
        out.u64(*state.delay_ms);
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

const std::optional<ReadyHold::Held>& ReadyHold::step(const chain::BlockTree& head)
{
    const auto& state = head.head_state();
    if (auto ready = ready_state_of(state)) {
        Held now;
        now.digest = digest(*ready);
        const chain::BlockStamp block =
            *state.contract().fire(ready->fire)->ready; // a copy: fire() returns a view by value
        now.number = block.number;
        now.block_ms = m_held && m_held->digest == now.digest ? m_held->block_ms : block.timestamp_ms;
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
