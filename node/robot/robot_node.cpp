#include "node/robot/robot_node.hpp"

#include "node/robot/event_fields.hpp"
#include "node/robot/event_log.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace swarm::robot {

namespace {

sync::SyncParams sync_params(const ScenarioConfig& config)
{
    sync::SyncParams p;
    // A message may arrive this long after its sending tick; its sender must still be judged by
    // the links of that tick.
    p.link_history = std::max(p.link_history, net::Delivery::max_transit_ticks(config.comm, config.clock.tick) + 2);
    if (config.chain.seal_until > 0.0)
        p.seal_until = static_cast<chain::TimestampMs>(std::llround(config.chain.seal_until * 1000.0));
    return p;
}

/// The trigger's hops are the network model's (lockstep): a block's for the chain-paced trigger,
/// a direct message's for the local countdown. In realtime DDS delivers within a control step
/// or two, which is all a robot can assume of it.
trigger::Params trigger_params(const ScenarioConfig& config, const chain::Genesis& genesis)
{
    const auto& contract = genesis.contract;
    const auto [least, most] =
        config.clock.mode != ClockMode::lockstep
            ? std::pair<Tick, Tick>{1, 2}
            : net::Delivery::transit_ticks(config.comm, config.clock.tick, contract.trigger == chain::Trigger::local);
    auto p = trigger::params_for(contract, least, most);
    p.period_ms = genesis.period_ms;
    return p;
}

} // namespace

RobotNode::RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key,
                     FaultyMinds minds)
    : m_id(id), m_tick_ms(static_cast<chain::TimestampMs>(std::llround(config.clock.tick * 1000.0))),
      m_tick_s(config.clock.tick), m_clock(LocalClock::of(config.clock, config.seed, id)), m_controller(config, id),
      m_network(config.clock.mode == ClockMode::lockstep
                    ? std::optional<net::Delivery>(std::in_place, config.comm, config.clock.tick, config.seed, id,
                                                   static_cast<std::size_t>(config.swarm.robots))
                    : std::nullopt),
      m_chain(genesis, id, static_cast<std::size_t>(config.swarm.robots), key,
              Rng(config.seed, rng_stream::sealer_base + id), sync_params(config)),
      m_trigger(trigger_params(config, genesis), m_chain.address()), m_minds(std::move(minds)),
      m_witnesses(genesis.contract.witnesses)
{
    if (genesis.contract.auto_delay)
        m_lag.emplace(trigger::ChainLag::Params{.period_ms = genesis.period_ms});
}

std::optional<sync::RestoreFailure> RobotNode::restore(const std::vector<chain::Block>& blocks)
{
    if (auto failure = m_chain.restore(blocks))
        return failure;
    m_view = glbs_view(m_chain.tree().head_state(), m_chain.address());
    m_blocks = head_glbs_blocks(m_chain.tree());
    if (m_lag)
        m_lag->restore(m_chain.tree());
    return std::nullopt;
}

controller::GlbsView glbs_view(const chain::ChainState& head, const chain::Address& self)
{
    controller::GlbsView view;
    const auto& contract = head.contract();
    // The scenario has one fire: the first one that counts is the one the swarm acts on.
    const auto fire = contract.counted_fire();
    if (!fire)
        return view;
    view.fire_known = true;
    view.fire = fire->id;
    view.fire_location = Vec2{fire->location.x_mm / 1000.0, fire->location.y_mm / 1000.0};
    view.confirmed = contract.has_confirmed(fire->id, self);
    view.async_switched = fire->async_switched();
    view.in_r_async = contract.in_r_async(fire->id, self);
    view.arrived = contract.has_arrived(fire->id, self);
    view.sync_ready = fire->sync_ready();
    view.in_r_sync = std::find(fire->r_sync.begin(), fire->r_sync.end(), self) != fire->r_sync.end();
    view.extinguisher = contract.is_extinguisher(fire->id, self);
    return view;
}

void hold_roles(controller::GlbsView& view, const trigger::ReadyState& state, const chain::Address& self)
{
    // A held state keeps the robot at the fire with its role while its head lacks the state's
    // blocks; what is on its chain (confirmed, arrived) stays the head's, so that a transaction a
    // reorg dropped is sent again.
    const auto member = [&](const std::vector<chain::Address>& list) {
        return std::find(list.begin(), list.end(), self) != list.end();
    };
    view.fire_known = true;
    view.fire = state.fire;
    view.fire_location = Vec2{state.location.x_mm / 1000.0, state.location.y_mm / 1000.0};
    view.async_switched = true;
    view.sync_ready = true;
    view.in_r_sync = member(state.r_sync);
    view.in_r_async = view.in_r_async || view.in_r_sync;
    view.extinguisher = member(state.extinguishers);
}

void mark_pending(controller::GlbsView& view, const std::vector<chain::Transaction>& own_pending)
{
    for (const auto& tx : own_pending) {
        if (std::holds_alternative<chain::ReportFire>(tx.call))
            view.report_pending = true;
        else if (std::holds_alternative<chain::ConfirmFire>(tx.call))
            view.confirm_pending = true;
        else
            view.arrival_pending = true;
    }
}

namespace {

chain::Call to_call(const controller::ChainRequest& r)
{
    using Kind = controller::ChainRequest::Kind;
    switch (r.kind) {
    case Kind::report_fire:
        return chain::ReportFire{chain::Location{static_cast<std::int32_t>(std::llround(r.location.x() * 1000.0)),
                                                 static_cast<std::int32_t>(std::llround(r.location.y() * 1000.0))}};
    case Kind::confirm_fire: return chain::ConfirmFire{r.fire};
    case Kind::confirm_arrival: return chain::ConfirmArrival{r.fire, {}};
    }
    return chain::ConfirmFire{r.fire};
}

/// Where this robot's range-and-bearing sensor puts each neighbour in the common frame, to the
/// millimetre: what it attests when a neighbour asks (issue 13).
std::map<RobotId, chain::Location> sightings(const SensorReadings& s)
{
    const auto mm = [](double m) { return static_cast<std::int32_t>(std::llround(m * 1000.0)); };
    std::map<RobotId, chain::Location> out;
    for (const auto& n : s.neighbours) {
        const double a = s.pose.theta + n.bearing;
        out[n.id] = chain::Location{mm(s.pose.x + n.range * std::cos(a)), mm(s.pose.y + n.range * std::sin(a))};
    }
    return out;
}

/// Answers older than this are from an earlier round of asking: the contract takes an
/// attestation up to ContractParams::attestation_max_age_ms before the block, and the rest of
/// that age is for the arrival to reach a block.
constexpr chain::TimestampMs fresh_attestation_ms = 1'000;

/// The facts that hold in `now` but did not in `before`, by the names of the event log.
std::vector<std::string> new_facts(const controller::GlbsView& before, const controller::GlbsView& now)
{
    std::vector<std::string> out;
    using controller::GlbsView;
    const std::pair<bool GlbsView::*, std::string_view> facts[] = {
        {&GlbsView::fire_known, values::fire_known},
        {&GlbsView::confirmed, values::confirmed},
        {&GlbsView::async_switched, values::async_switched},
        {&GlbsView::in_r_async, values::in_r_async},
        {&GlbsView::arrived, values::arrived},
        {&GlbsView::sync_ready, values::sync_ready},
        {&GlbsView::in_r_sync, values::in_r_sync},
        {&GlbsView::extinguisher, values::extinguisher},
    };
    for (const auto& [member, name] : facts)
        if (now.*member && !(before.*member))
            out.emplace_back(name);
    return out;
}

} // namespace

void RobotNode::request(const controller::ChainRequest& r, chain::TimestampMs now, RobotEvents& events)
{
    if (r.kind == controller::ChainRequest::Kind::confirm_arrival && m_witnesses > 1) {
        m_arrival_wanted = r.fire;
        m_chain.request_attestations(r.fire);
        events.requests.emplace_back(values::ask_attestations);
        return;
    }
    chain::Call call = to_call(r);
    if (auto* arrival = std::get_if<chain::ConfirmArrival>(&call))
        stamp_arrival(*arrival, now, events);
    m_chain.submit(call);
    note_request(call, events);
}

void RobotNode::stamp_arrival(chain::ConfirmArrival& arrival, chain::TimestampMs now, RobotEvents& events)
{
    if (m_trigger.params().ready_on != chain::ReadyOn::state)
        return; // the paper's arrival carries no time
    // The first time it arrived, and the Δt it proposed then, in every arrival it sends again: a
    // reorg that dropped one must not make the same arrivals another state.
    arrival.at_ms = m_arrived_at.try_emplace(arrival.fire, now).first->second;
    if (!m_lag)
        return;
    const auto [proposal, first] = m_proposed.try_emplace(arrival.fire, m_lag->proposal_ms());
    arrival.delay_ms = proposal->second;
    for (const auto& mind : m_minds)
        mind->arrival(arrival, events.byzantine);
    if (first)
        events.delay_proposal_ms = arrival.delay_ms;
}

void RobotNode::note_request(const chain::Call& call, RobotEvents& events)
{
    events.requests.emplace_back(call_name(call));
    if (const auto* report = std::get_if<chain::ReportFire>(&call))
        events.report_at = report->location;
}

void RobotNode::send_attested_arrival(chain::TimestampMs now, RobotEvents& events)
{
    if (!m_arrival_wanted)
        return;
    auto attestations =
        m_chain.attestations(*m_arrival_wanted, now > fresh_attestation_ms ? now - fresh_attestation_ms : 0);
    if (attestations.size() + 1 < m_witnesses)
        return; // the controller asks again after its resend period
    attestations.resize(m_witnesses - 1);
    chain::ConfirmArrival arrival{*m_arrival_wanted, std::move(attestations)};
    stamp_arrival(arrival, now, events);
    const chain::Call call = std::move(arrival);
    m_chain.submit(call);
    note_request(call, events);
    m_arrival_wanted.reset();
}

RobotStep RobotNode::step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox)
{
    // The range-and-bearing neighbours are exactly this robot's links of this tick.
    std::vector<RobotId> neighbours;
    neighbours.reserve(sensors.neighbours.size());
    for (const auto& n : sensors.neighbours)
        neighbours.push_back(n.id);

    RobotEvents events;
    if (m_network) {
        // Only established links are peers: the chain node talks to nobody else.
        auto delivery = m_network->step(sensors.tick, neighbours, std::move(inbox));
        inbox = std::move(delivery.delivered);
        neighbours = std::move(delivery.peers);
        events.network = delivery.report;
    }

    // World time for the log and the metrics; the robot's own clock for everything it does.
    const chain::TimestampMs world_ms = sensors.tick * m_tick_ms;
    const double world_s = static_cast<double>(sensors.tick) * m_tick_s;
    const chain::TimestampMs now = m_clock ? m_clock->ms(world_s) : world_ms;
    sync::StepReport report;
    RobotStep out;
    for (auto& mind : m_minds)
        for (const auto& lie : mind->before_step(m_chain, sensors, now, events.byzantine))
            note_request(lie, events);
    if (m_witnesses > 1)
        m_chain.see(sightings(sensors));
    out.outbox = m_chain.step(sensors.tick, now, neighbours, std::move(inbox), report);
    if (m_lag)
        m_lag->step(m_chain.tree(), now);
    for (auto& mind : m_minds)
        mind->after_step(m_chain, sensors.tick, now, neighbours, report, out.outbox, events.byzantine);
    auto shot = m_trigger.step(m_chain.tree(), m_clock ? m_clock->seconds(world_s) : world_s, m_chain.countdowns());
    if (shot.say) {
        for (auto& mind : m_minds)
            mind->countdown(*shot.say, events.byzantine);
        for (auto& m : m_chain.tell_neighbours(*shot.say))
            out.outbox.push_back(std::move(m));
    }
    events.countdowns_refused = shot.refused;
    report.messages_out = out.outbox.size();

    auto view = glbs_view(m_chain.tree().head_state(), m_chain.address());
    if (const auto& held = m_trigger.held())
        hold_roles(view, held->state, m_chain.address());
    view.triggered = shot.shoot;
    mark_pending(view, m_chain.pool().pending(m_chain.address()));
    controller::GlbsView told = view;
    for (const auto& mind : m_minds)
        mind->mislead(told);
    auto decision = m_controller.step(sensors, told);
    if (view.arrived || view.sync_ready)
        m_arrival_wanted.reset(); // an arrival now would revert
    send_attested_arrival(now, events);
    for (const auto& r : decision.requests)
        request(r, now, events);
    events.glbs = new_facts(m_view, view);
    events.glbs_lost = new_facts(view, m_view);
    // The blocks that switched the A-GLBS and made the S-GLBS ready change in a reorg even while
    // the facts stay: the metrics follow the final chain's blocks, and replay every change of the
    // ready block to answer every Δt (run/metrics).
    const auto blocks = head_glbs_blocks(m_chain.tree());
    if (blocks.switch_block != m_blocks.switch_block)
        events.switch_block = blocks.switch_block;
    if (blocks.ready_block != m_blocks.ready_block) {
        events.ready_block = blocks.ready_block;
        if (blocks.ready_block) {
            const auto& contract = m_chain.tree().head_state().contract();
            events.ready_ms = contract.fire(view.fire)->ready->timestamp_ms;
            events.trigger_ms = contract.trigger_time_ms(view.fire);
        }
    }
    m_blocks = blocks;
    if (m_trigger.params().ready_on == chain::ReadyOn::state) {
        const auto& held = m_trigger.held();
        const auto name = held ? std::optional(held->digest) : std::nullopt;
        const auto since = held ? std::optional(held->state.since_ms) : std::nullopt;
        if (name != m_held_state || since != m_held_since) {
            events.ready_state = name;
            events.state_ms = since;
            events.state_block_ms = held ? std::optional(held->block_ms) : std::nullopt;
            events.state_delay_ms = held ? held->state.delay_ms : std::nullopt;
        }
        m_held_state = name;
        m_held_since = since;
    }
    if (decision.actuation.behaviour != m_last_actuation.behaviour)
        events.behaviour = decision.actuation.behaviour;
    if (decision.actuation.water != m_last_actuation.water)
        events.water = decision.actuation.water;
    m_view = view;
    m_last_actuation = decision.actuation;

    out.actuation = decision.actuation;
    out.event_line = event_line(sensors.tick, world_ms, report, events);
    return out;
}

} // namespace swarm::robot
