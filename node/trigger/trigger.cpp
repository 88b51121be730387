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
    // Six of the slowest hops: the go crosses the robots at the fire (one hop when they all see
    // each other, as the paper's R_sync around one patch does), and a copy at nominal transit,
    // one of which is said every step, has time to correct a slow one (docs/triggers.md). The
    // last holding can reach the far side of the patch three slow hops after its holder's gate
    // opened, and a gate that opens that late refused every honest count with a horizon of three:
    // 3 of the 8 drifted-clock failures on geth shot one tick apart so (issue 23).
    // Bounded so that a count fits the wire's int32 whatever the model says.
    p.horizon_steps = std::min<Tick>(6 * std::max<Tick>(1, max_transit), 1'000'000);
    // Honest gates open as the holdings cross R_sync, up to the horizon's hops apart (two robots
    // on either side of the patch are two hops apart): with one slow hop of slack such robots
    // refused each other's counts and shot ticks apart (docs/decisions.md). A liar still makes
    // nobody shoot before its own gate opened and one hop passed.
    p.slack_steps = std::max<Tick>(1, p.horizon_steps - p.hop_steps);
    return p;
}

Trigger::Trigger(Params params, chain::Address self) : m_params(params), m_self(self) {}

std::optional<Trigger::Ready> Trigger::ready_of(const chain::BlockTree& head)
{
    if (m_params.ready_on == chain::ReadyOn::state) {
        const auto& held = m_hold.step(head);
        if (!held)
            return std::nullopt;
        const auto& s = held->state;
        return Ready{
            s.fire,
            held->digest,
            held->number,
            trigger_ms(s.since_ms, held->block_ms, s.delay_ms.value_or(m_params.imposed_delay_ms), m_params.period_ms),
            s.extinguishers,
            s.r_sync};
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
        m_gate.reset();
        m_count.reset();
        m_steps_at_zero = 0;
    }
    m_ready = std::move(ready);
    if (!m_ready)
        return Step{};
    switch (m_params.kind) {
    case chain::Trigger::paper: return Step{m_ready->trigger_ms && reached(clock_s, *m_ready->trigger_ms)};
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
    const auto in = [](const std::vector<chain::Address>& list, const chain::Address& a) {
        return std::find(list.begin(), list.end(), a) != list.end();
    };
    if (!in(ready.r_sync, m_self))
        return Step{};
    const auto& shooters = ready.extinguishers;
    Step out;
    if (m_count && *m_count > 0)
        --*m_count; // a step passed
    else if (m_count)
        ++m_steps_at_zero;
    // Only extinguishers are worth naming: the gate waits for them alone, and a message stays
    // R_est holdings long whatever a neighbour claims. Each holding is its holder's own signed
    // word (the sync node checked it), so nobody opens a gate by naming others.
    if (in(shooters, m_self))
        m_holders.try_emplace(m_self); // signed by the node on the way out
    std::vector<std::uint32_t> counts;
    for (const auto& [from, c] : heard) {
        if (c.fire != ready.fire || c.ready_block != ready.block)
            continue; // another fork's countdown: its robots have not agreed on this block
        if (!in(ready.r_sync, c.signer)) {
            ++out.refused.outsider; // only the robots at the fire have a say
            continue;
        }
        for (const auto& h : c.holders)
            if (in(shooters, h.holder) && h.holder != m_self)
                m_holders.try_emplace(h.holder, h.signature);
        if (c.steps) {
            // Said one nominal hop ago: now that many steps fewer are left.
            counts.push_back(*c.steps > m_params.hop_steps ? *c.steps - static_cast<std::uint32_t>(m_params.hop_steps)
                                                           : std::uint32_t{0});
        }
    }
    if (!m_gate && m_holders.size() == shooters.size()) {
        m_gate = m_step;
        m_count = static_cast<std::uint32_t>(m_params.horizon_steps);
    }
    // A count is taken only once this robot's own gate is open, and never more than one slow
    // hop below what its own gate says: an honest member's gate opens at most that much earlier.
    // So a member of R_sync that lies (false_countdown) moves nobody's shot by more than the
    // slack, and none before every extinguisher signed that it holds the block.
    for (const auto count : counts) {
        if (!m_gate)
            break; // its holdings come with the counts: the gate opens once they are all here
        // Signed: the count a gate gives reaches 0, and the slack goes below it.
        const auto since_gate = static_cast<std::int64_t>(m_step - *m_gate);
        const auto natural = std::max<std::int64_t>(0, static_cast<std::int64_t>(m_params.horizon_steps) - since_gate);
        const auto floor = natural - static_cast<std::int64_t>(m_params.slack_steps);
        if (static_cast<std::int64_t>(count) < floor) {
            ++out.refused.too_low; // an honest gate may have opened the slack earlier: down to the floor
            m_count = std::min(*m_count, static_cast<std::uint32_t>(std::max<std::int64_t>(0, floor)));
            continue;
        }
        m_count = std::min(*m_count, count);
    }
    out.shoot = m_count && *m_count == 0;
    out.countdown = m_count;
    // A horizon after its shot, whoever could still hear the go has.
    if (m_steps_at_zero <= m_params.horizon_steps) {
        sync::Countdown say{ready.fire, ready.block, {}, m_count};
        for (const auto& [holder, signature] : m_holders)
            say.holders.push_back({holder, signature});
        out.say = std::move(say);
    }
    return out;
}

} // namespace swarm::trigger
