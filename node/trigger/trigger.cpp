#include "node/trigger/trigger.hpp"

#include <algorithm>

namespace swarm::trigger {

Params params_for(const chain::ContractParams& contract, Tick min_transit, Tick max_transit)
{
    Params p;
    p.kind = contract.trigger;
    p.blocks = contract.trigger_blocks;
    p.ready_on = contract.ready_on;
    p.imposed_delay_ms = contract.imposed_delay_ms;
    p.hop_steps = std::max<Tick>(1, min_transit);
    // Three of the slowest hops: the go crosses the robots at the fire (one hop when they all see
    // each other, as the paper's R_sync around one patch does), and a copy at nominal transit,
    // one of which is said every step, has time to correct a slow one (docs/triggers.md).
    // Bounded so that a count fits the wire's int32 whatever the model says.
    p.horizon_steps = std::min<Tick>(3 * std::max<Tick>(1, max_transit), 1'000'000);
    return p;
}

Trigger::Trigger(Params params, chain::Address self) : m_params(params), m_self(self) {}

std::optional<Trigger::Ready> Trigger::ready_of(const chain::BlockTree& head)
{
    if (m_params.ready_on == chain::ReadyOn::state) {
        const auto& held = m_hold.step(head);
        if (!held)
            return std::nullopt;
        return Ready{
            held->state.fire,          held->digest,      held->number, held->since_ms + m_params.imposed_delay_ms,
            held->state.extinguishers, held->state.r_sync};
    }
    const auto fire = head.head_state().contract().counted_fire();
    if (!fire || !fire->ready)
        return std::nullopt;
    const auto block = head.canonical(fire->ready->number);
    if (!block)
        return std::nullopt;
    return Ready{fire->id, *block, fire->ready->number, fire->trigger_time_ms, fire->extinguishers, fire->r_sync};
}

Step Trigger::step(const chain::BlockTree& head, double clock_s,
                   const std::vector<std::pair<RobotId, sync::Countdown>>& heard)
{
    ++m_step;
    auto ready = ready_of(head);
    // A head with another ready block (a reorg) starts the protocol over for that block.
    if (!ready || !m_ready || ready->block != m_ready->block) {
        m_due.reset();
        m_holders.clear();
        m_count.reset();
        m_steps_at_zero = 0;
    }
    m_ready = std::move(ready);
    if (!m_ready)
        return Step{};
    switch (m_params.kind) {
    case chain::Trigger::paper:
        return Step{m_ready->trigger_ms &&
                    clock_s + same_instant >= static_cast<double>(*m_ready->trigger_ms) / 1000.0};
    case chain::Trigger::chain_paced: return Step{chain_paced(head, *m_ready)};
    case chain::Trigger::local: return local(*m_ready, heard);
    }
    return Step{};
}

bool Trigger::chain_paced(const chain::BlockTree& head, const Ready& ready)
{
    if (!m_due) {
        if (!ready.number)
            return false; // a held state's blocks are not on this head (yet)
        const auto at = head.canonical(*ready.number + m_params.blocks);
        if (!at)
            return false;
        // Its own block reaches its neighbours one transit after it holds it.
        const bool sealed_here = head.find(*at)->header.sealer == m_self;
        m_due = m_step + (sealed_here ? m_params.hop_steps : 0);
    }
    return m_step >= *m_due;
}

Step Trigger::local(const Ready& ready, const std::vector<std::pair<RobotId, sync::Countdown>>& heard)
{
    // The robots at the fire agree among themselves; a robot elsewhere whose head is ready has
    // nothing to add and would only load its links.
    if (std::find(ready.r_sync.begin(), ready.r_sync.end(), m_self) == ready.r_sync.end())
        return Step{};
    const auto& shooters = ready.extinguishers;
    const auto is_shooter = [&](const chain::Address& a) {
        return std::find(shooters.begin(), shooters.end(), a) != shooters.end();
    };
    if (m_count && *m_count > 0)
        --*m_count; // a step passed
    else if (m_count)
        ++m_steps_at_zero;
    // Only extinguishers are worth naming: the gate waits for them alone, and a message stays
    // R_est addresses long whatever a neighbour claims.
    if (is_shooter(m_self))
        m_holders.insert(m_self);
    for (const auto& [from, c] : heard) {
        if (c.fire != ready.fire || c.ready_block != ready.block)
            continue; // another fork's countdown: its robots have not agreed on this block
        for (const auto& a : c.holders)
            if (is_shooter(a))
                m_holders.insert(a);
        if (c.steps) {
            // Said one nominal hop ago: now that many steps fewer are left.
            const auto now = *c.steps > m_params.hop_steps ? *c.steps - static_cast<std::uint32_t>(m_params.hop_steps)
                                                           : std::uint32_t{0};
            m_count = m_count ? std::min(*m_count, now) : now;
        }
    }
    if (!m_count && m_holders.size() == shooters.size())
        m_count = static_cast<std::uint32_t>(m_params.horizon_steps);
    Step out;
    out.shoot = m_count && *m_count == 0;
    out.countdown = m_count;
    // A horizon after its shot, whoever could still hear the go has.
    if (m_steps_at_zero <= m_params.horizon_steps)
        out.say = sync::Countdown{ready.fire, ready.block, {m_holders.begin(), m_holders.end()}, m_count};
    return out;
}

} // namespace swarm::trigger
