#include "node/robot/event_log.hpp"

#include "node/chain/genesis.hpp"
#include "node/robot/event_record.hpp"
#include "node/trigger/ready_hold.hpp"

namespace swarm::robot {

namespace {

rec::HashHex hex(const chain::Hash& hash) { return {chain::to_hex(hash)}; }

rec::OrNull<rec::HashHex> hex_or_null(const std::optional<chain::Hash>& hash)
{
    return hash ? rec::OrNull<rec::HashHex>{hex(*hash)} : rec::OrNull<rec::HashHex>{};
}

std::optional<rec::OrNull<rec::HashHex>> changed(const std::optional<std::optional<chain::Hash>>& hash)
{
    if (!hash)
        return std::nullopt;
    return hex_or_null(*hash);
}

std::vector<rec::AddressHex> addresses(const std::vector<chain::Address>& items)
{
    std::vector<rec::AddressHex> out;
    for (const auto& a : items)
        out.push_back({chain::to_hex(a)});
    return out;
}

std::optional<std::int64_t> ms(const std::optional<chain::TimestampMs>& t)
{
    return t ? std::optional(static_cast<std::int64_t>(*t)) : std::nullopt;
}

} // namespace

std::string_view call_name(const chain::Call& call)
{
    switch (call.index()) {
    case 0: return values::report_fire;
    case 1: return values::confirm_fire;
    default: return values::confirm_arrival;
    }
}

std::string event_line(Tick tick, chain::TimestampMs now_ms, const sync::StepReport& r, const RobotEvents& robot)
{
    if (r.messages_in == 0 && r.messages_out == 0 && r.head_changes.empty() && r.sealed.empty() && r.sent.empty() &&
        r.dropped.empty() && r.reverted.empty() && r.equivocations.empty() && r.pool_refused.empty() && robot.empty())
        return {};
    EventRecord e;
    e.tick = tick;
    e.t_ms = static_cast<std::int64_t>(now_ms);
    e.in = r.messages_in;
    e.out = r.messages_out;
    for (const auto& h : r.head_changes)
        e.head.push_back({hex(h.head), h.height, h.reorg});
    for (const auto& hash : r.sealed)
        e.sealed.push_back(hex(hash));
    for (const auto& t : r.sent)
        e.tx.push_back({t.nonce, std::string(call_name(t.call))});
    for (const auto& d : r.dropped)
        e.dropped.push_back({d.sender, std::string(sync::to_string(d.reason)), d.detail});
    for (const auto& v : r.reverted)
        e.reverted.push_back({v.nonce, std::string(call_name(v.call)), std::string(chain::to_string(v.reason))});
    if (!robot.network.empty())
        e.net = NetRecord{robot.network.lost, robot.network.cut, robot.network.overflow};
    e.request = robot.requests;
    if (robot.report_at)
        e.report_at = rec::PlaceMm{robot.report_at->x_mm, robot.report_at->y_mm};
    e.glbs = robot.glbs;
    e.glbs_lost = robot.glbs_lost;
    e.switch_block = changed(robot.switch_block);
    e.ready_block = changed(robot.ready_block);
    e.ready_ms = ms(robot.ready_ms);
    e.trigger_ms = ms(robot.trigger_ms);
    e.ready_state = changed(robot.ready_state);
    e.state_ms = ms(robot.state_ms);
    e.state_block_ms = ms(robot.state_block_ms);
    e.state_delay_ms = ms(robot.state_delay_ms);
    e.delay_proposal_ms = ms(robot.delay_proposal_ms);
    if (robot.behaviour)
        e.behaviour = std::string(to_string(*robot.behaviour));
    if (robot.water)
        e.water = *robot.water ? "on" : "off";
    if (!robot.countdowns_refused.empty())
        e.countdown_refused = RefusedRecord{robot.countdowns_refused.outsider, robot.countdowns_refused.too_low};
    for (const auto& [deed, count] : robot.byzantine)
        e.byzantine.items.emplace_back(deed, count);
    for (const auto& q : r.equivocations)
        e.equivocation.push_back({{chain::to_hex(q.sealer)}, q.height});
    for (const auto& [error, count] : r.pool_refused)
        e.pool_refused.items.emplace_back(std::string(chain::to_string(error)), count);
    return rec::encode(e);
}

std::string final_line(Tick tick, const sync::SyncNode& chain)
{
    const auto& tree = chain.tree();
    FinalRecord f;
    f.height = tree.height();
    f.head = hex(tree.head_hash());
    f.td = tree.total_difficulty();
    f.address = {chain::to_hex(chain.address())};
    f.genesis = hex(chain::genesis_hash(tree.genesis()));
    if (const auto fire = tree.head_state().contract().counted_fire()) {
        const auto head = head_glbs_blocks(tree);
        FinalFireRecord x;
        x.location = rec::PlaceMm{fire->location.x_mm, fire->location.y_mm};
        x.switch_block = hex_or_null(head.switch_block);
        x.ready_block = hex_or_null(head.ready_block);
        if (fire->ready)
            x.ready_ms.value = static_cast<std::int64_t>(fire->ready->timestamp_ms);
        x.trigger_ms.value = ms(fire->trigger_time_ms);
        x.r_async = addresses(fire->r_async);
        x.r_sync = addresses(fire->r_sync);
        x.extinguishers = addresses(fire->extinguishers);
        if (tree.head_state().contract().params().ready_on == chain::ReadyOn::state) {
            const auto state = trigger::ready_state_of(tree.head_state());
            x.ready_state = hex_or_null(state ? std::optional(trigger::digest(*state)) : std::nullopt);
            x.state_ms = state ? rec::OrNull<std::int64_t>{static_cast<std::int64_t>(state->since_ms)}
                               : rec::OrNull<std::int64_t>{};
            if (state && state->delay_ms)
                x.state_delay_ms = static_cast<std::int64_t>(*state->delay_ms);
        }
        f.fire.value = std::move(x);
    }
    EventRecord line;
    line.tick = tick;
    line.final = std::move(f);
    return rec::encode(line);
}

GlbsBlocks head_glbs_blocks(const chain::BlockTree& tree)
{
    GlbsBlocks out;
    // The scenario acts on the first fire that counts (docs/decisions.md); its blocks are on the head's
    // canonical chain at the numbers the contract stamped.
    const auto fire = tree.head_state().contract().counted_fire();
    if (fire && fire->switched)
        out.switch_block = tree.canonical(fire->switched->number);
    if (fire && fire->ready)
        out.ready_block = tree.canonical(fire->ready->number);
    return out;
}

} // namespace swarm::robot
