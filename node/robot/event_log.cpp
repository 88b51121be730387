#include "node/robot/event_log.hpp"

#include "common/json.hpp"
#include "node/chain/genesis.hpp"
#include "node/robot/event_fields.hpp"
#include "node/trigger/ready_hold.hpp"

namespace swarm::robot {

namespace {

namespace f = fields;

void hash_or_null(JsonWriter& w, const std::optional<chain::Hash>& hash)
{
    if (hash)
        w.value(chain::to_hex(*hash));
    else
        w.null();
}

template <typename Bytes> void hex_list(JsonWriter& w, const std::vector<Bytes>& items)
{
    w.begin_array();
    for (const auto& item : items)
        w.value(chain::to_hex(item));
    w.end_array();
}

void string_list(JsonWriter& w, std::string_view key, const std::vector<std::string>& items)
{
    if (!items.empty())
        w.key(key).array(items);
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
    JsonWriter w;
    w.begin_object();
    w.key(f::tick).value(tick);
    w.key(f::t_ms).value(now_ms);
    w.key(f::in).value(r.messages_in);
    w.key(f::out).value(r.messages_out);
    if (!r.head_changes.empty()) {
        w.key(f::head).begin_array();
        for (const auto& h : r.head_changes) {
            w.begin_object();
            w.key(f::hash).value(chain::to_hex(h.head));
            w.key(f::height).value(h.height);
            w.key(f::reorg).value(h.reorg);
            w.end_object();
        }
        w.end_array();
    }
    if (!r.sealed.empty()) {
        w.key(f::sealed);
        hex_list(w, r.sealed);
    }
    if (!r.sent.empty()) {
        w.key(f::tx).begin_array();
        for (const auto& t : r.sent)
            w.begin_object().key(f::nonce).value(t.nonce).key(f::call).value(call_name(t.call)).end_object();
        w.end_array();
    }
    if (!r.dropped.empty()) {
        w.key(f::dropped).begin_array();
        for (const auto& d : r.dropped) {
            w.begin_object();
            w.key(f::from).value(d.sender);
            w.key(f::reason).value(sync::to_string(d.reason));
            w.key(f::detail).value(d.detail);
            w.end_object();
        }
        w.end_array();
    }
    if (!r.reverted.empty()) {
        w.key(f::reverted).begin_array();
        for (const auto& v : r.reverted) {
            w.begin_object();
            w.key(f::nonce).value(v.nonce);
            w.key(f::call).value(call_name(v.call));
            w.key(f::reason).value(chain::to_string(v.reason));
            w.end_object();
        }
        w.end_array();
    }
    if (!robot.network.empty()) {
        w.key(f::net).begin_object();
        w.key(f::lost).value(robot.network.lost);
        w.key(f::cut).value(robot.network.cut);
        w.key(f::overflow).value(robot.network.overflow);
        w.end_object();
    }
    string_list(w, f::request, robot.requests);
    if (robot.report_at)
        w.key(f::report_at).begin_array().value(robot.report_at->x_mm).value(robot.report_at->y_mm).end_array();
    string_list(w, f::glbs, robot.glbs);
    string_list(w, f::glbs_lost, robot.glbs_lost);
    if (robot.switch_block)
        hash_or_null(w.key(f::switch_block), *robot.switch_block);
    if (robot.ready_block)
        hash_or_null(w.key(f::ready_block), *robot.ready_block);
    if (robot.ready_ms)
        w.key(f::ready_ms).value(*robot.ready_ms);
    if (robot.trigger_ms)
        w.key(f::trigger_ms).value(*robot.trigger_ms);
    if (robot.ready_state)
        hash_or_null(w.key(f::ready_state), *robot.ready_state);
    if (robot.state_ms)
        w.key(f::state_ms).value(*robot.state_ms);
    if (robot.state_block_ms)
        w.key(f::state_block_ms).value(*robot.state_block_ms);
    if (robot.behaviour)
        w.key(f::behaviour).value(to_string(*robot.behaviour));
    if (robot.water)
        w.key(f::water).value(*robot.water ? "on" : "off");
    if (!robot.countdowns_refused.empty()) {
        w.key(f::countdown_refused).begin_object();
        w.key(f::outsider).value(robot.countdowns_refused.outsider);
        w.key(f::too_low).value(robot.countdowns_refused.too_low);
        w.end_object();
    }
    if (!robot.byzantine.empty()) {
        w.key(f::byzantine).begin_object();
        for (const auto& [deed, count] : robot.byzantine)
            w.key(deed).value(count);
        w.end_object();
    }
    if (!r.equivocations.empty()) {
        w.key(f::equivocation).begin_array();
        for (const auto& e : r.equivocations)
            w.begin_object().key(f::sealer).value(chain::to_hex(e.sealer)).key(f::height).value(e.height).end_object();
        w.end_array();
    }
    if (!r.pool_refused.empty()) {
        w.key(f::pool_refused).begin_object();
        for (const auto& [error, count] : r.pool_refused)
            w.key(chain::to_string(error)).value(count);
        w.end_object();
    }
    w.end_object();
    return w.str();
}

std::string final_line(Tick tick, const sync::SyncNode& chain)
{
    const auto& tree = chain.tree();
    JsonWriter w;
    w.begin_object();
    w.key(f::tick).value(tick);
    w.key(f::final_head).begin_object();
    w.key(f::height).value(tree.height());
    w.key(f::head).value(chain::to_hex(tree.head_hash()));
    w.key(f::td).value(tree.total_difficulty());
    w.key(f::address).value(chain::to_hex(chain.address()));
    w.key(f::genesis).value(chain::to_hex(chain::genesis_hash(tree.genesis())));
    w.key(f::fire);
    const auto fire = tree.head_state().contract().counted_fire();
    if (!fire) {
        w.null();
    } else {
        const auto head = head_glbs_blocks(tree);
        w.begin_object();
        w.key(f::location).begin_array().value(fire->location.x_mm).value(fire->location.y_mm).end_array();
        hash_or_null(w.key(f::switch_block), head.switch_block);
        hash_or_null(w.key(f::ready_block), head.ready_block);
        w.key(f::ready_ms);
        if (fire->ready)
            w.value(fire->ready->timestamp_ms);
        else
            w.null();
        w.key(f::trigger_ms).value(fire->trigger_time_ms);
        w.key(f::r_async);
        hex_list(w, fire->r_async);
        w.key(f::r_sync);
        hex_list(w, fire->r_sync);
        w.key(f::extinguishers);
        hex_list(w, fire->extinguishers);
        if (tree.head_state().contract().params().ready_on == chain::ReadyOn::state) {
            const auto state = trigger::ready_state_of(tree.head_state());
            hash_or_null(w.key(f::ready_state), state ? std::optional(trigger::digest(*state)) : std::nullopt);
            w.key(f::state_ms);
            if (state)
                w.value(state->since_ms);
            else
                w.null();
        }
        w.end_object();
    }
    w.end_object();
    w.end_object();
    return w.str();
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
