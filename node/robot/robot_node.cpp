#include "node/robot/robot_node.hpp"

#include "node/robot/event_log.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::robot {

namespace {

sync::SyncParams sync_params(const ScenarioConfig& config)
{
    sync::SyncParams p;
    if (config.chain.seal_until > 0.0)
        p.seal_until = static_cast<chain::TimestampMs>(std::llround(config.chain.seal_until * 1000.0));
    return p;
}

} // namespace

RobotNode::RobotNode(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id, chain::KeyPair key)
    : m_id(id), m_tick_ms(static_cast<chain::TimestampMs>(std::llround(config.clock.tick * 1000.0))),
      m_controller(config, id),
      m_chain(genesis, id, static_cast<std::size_t>(config.swarm.robots), std::move(key),
              Rng(config.seed, rng_stream::sealer_base + id), sync_params(config))
{
}

controller::GlbsView glbs_view(const chain::ChainState& head, const chain::Address& self)
{
    controller::GlbsView view;
    const auto& contract = head.contract();
    // The scenario has one fire: the first one reported is the one the swarm acts on.
    const auto fire = contract.fire(0);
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
    if (fire->trigger_time_ms)
        view.trigger_time = static_cast<double>(*fire->trigger_time_ms) / 1000.0;
    return view;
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
    case Kind::confirm_arrival: return chain::ConfirmArrival{r.fire};
    }
    return chain::ConfirmFire{r.fire};
}

std::string request_name(const controller::ChainRequest& r)
{
    using Kind = controller::ChainRequest::Kind;
    switch (r.kind) {
    case Kind::report_fire: return "report_fire";
    case Kind::confirm_fire: return "confirm_fire";
    case Kind::confirm_arrival: return "confirm_arrival";
    }
    return "unknown";
}

/// The facts that hold in `now` but did not in `before`, by the names of the event log.
std::vector<std::string> new_facts(const controller::GlbsView& before, const controller::GlbsView& now)
{
    std::vector<std::string> out;
    const std::pair<bool controller::GlbsView::*, const char*> facts[] = {
        {&controller::GlbsView::fire_known, "fire_known"},     {&controller::GlbsView::confirmed, "confirmed"},
        {&controller::GlbsView::async_switched, "async_switched"}, {&controller::GlbsView::in_r_async, "in_r_async"},
        {&controller::GlbsView::arrived, "arrived"},           {&controller::GlbsView::sync_ready, "sync_ready"},
        {&controller::GlbsView::in_r_sync, "in_r_sync"},       {&controller::GlbsView::extinguisher, "extinguisher"},
    };
    for (const auto& [member, name] : facts)
        if (now.*member && !(before.*member))
            out.emplace_back(name);
    return out;
}

} // namespace

RobotStep RobotNode::step(const SensorReadings& sensors, std::vector<sync::ChainMessage> inbox)
{
    // The range-and-bearing neighbours are exactly this robot's links of this tick.
    std::vector<RobotId> neighbours;
    neighbours.reserve(sensors.neighbours.size());
    for (const auto& n : sensors.neighbours)
        neighbours.push_back(n.id);

    const chain::TimestampMs now = sensors.tick * m_tick_ms;
    sync::StepReport report;
    RobotStep out;
    out.outbox = m_chain.step(sensors.tick, now, neighbours, std::move(inbox), report);

    const auto view = glbs_view(m_chain.tree().head_state(), m_chain.address());
    auto decision = m_controller.step(sensors, view);
    RobotEvents events;
    for (const auto& request : decision.requests) {
        m_chain.submit(to_call(request));
        events.requests.push_back(request_name(request));
    }
    events.glbs = new_facts(m_view, view);
    events.glbs_lost = new_facts(view, m_view);
    // The ready block can change in a reorg even while the S-GLBS stays ready: the metrics
    // replay every change to answer every Δt (world/metrics).
    std::optional<chain::TimestampMs> ready_ms;
    if (view.sync_ready)
        ready_ms = m_chain.tree().head_state().contract().fire(view.fire)->ready->timestamp_ms;
    if (ready_ms && ready_ms != m_ready_ms) {
        events.ready_ms = ready_ms;
        events.trigger_ms = m_chain.tree().head_state().contract().trigger_time_ms(view.fire);
    }
    m_ready_ms = ready_ms;
    if (decision.actuation.behaviour != m_last_actuation.behaviour)
        events.behaviour = decision.actuation.behaviour;
    if (decision.actuation.water != m_last_actuation.water)
        events.water = decision.actuation.water;
    m_view = view;
    m_last_actuation = decision.actuation;

    out.actuation = decision.actuation;
    out.event_line = event_line(sensors.tick, now, report, events);
    return out;
}

} // namespace swarm::robot
