#include "node/controller/controller.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::controller {

namespace {

// Tunables the config does not carry, in physical units so they keep their meaning if the tick
// changes.
constexpr double on_patch_distance = 0.05; // m past the patch's edge: the ground sensors sit 3 cm
                                           // ahead of the centre, so this puts the body on the patch
constexpr double shoot_duration = 1.0;     // s of water

// Block timestamps are whole milliseconds; a tick's sim time is k × tick in floating point. Anything
// closer than a microsecond is the same instant, so every robot agrees on the trigger tick.
constexpr double same_instant = 1e-6; // s

Tick to_ticks(double seconds, double tick) { return static_cast<Tick>(std::llround(seconds / tick)); }

ChainRequest report_fire(const Vec2& location)
{
    ChainRequest r;
    r.kind = ChainRequest::Kind::report_fire;
    r.location = location;
    return r;
}

ChainRequest about_fire(ChainRequest::Kind kind, std::uint32_t fire)
{
    ChainRequest r;
    r.kind = kind;
    r.fire = fire;
    return r;
}

} // namespace

Controller::Params Controller::params_from(const ScenarioConfig& config)
{
    Params p;
    p.walk = RandomWalk::params_from(config);
    p.navigate = Navigator::params_from(config);
    p.tick = config.clock.tick;
    p.on_patch_ticks = to_ticks(on_patch_distance / config.robot.cruise_speed, config.clock.tick);
    p.shoot_ticks = to_ticks(shoot_duration, config.clock.tick);
    return p;
}

Controller::Controller(const ScenarioConfig& config, RobotId id)
    : m_params(params_from(config)),
      m_walk(m_params.walk, Rng(config.seed, rng_stream::controller_base + id)),
      m_navigator(m_params.navigate)
{
}

ControllerOutput Controller::step(const SensorReadings& sensors, const GlbsView& view)
{
    // Each handler may move to the next behaviour and then acts in it in the same tick, so a
    // switch, an arrival or the trigger takes effect at the tick that causes it.
    ControllerOutput out;
    switch (m_behaviour) {
    case Behaviour::detect_fire: detect_fire(sensors, view, out); break;
    case Behaviour::navigate_to_fire: navigate_to_fire(sensors, view, out); break;
    case Behaviour::at_fire: at_fire(sensors, view, out); break;
    case Behaviour::extinguish: extinguish(sensors, out); break;
    case Behaviour::done: break; // stopped, water off
    }
    out.actuation.behaviour = m_behaviour;
    return out;
}

void Controller::detect_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (!view.fire_known && !m_reported && sees_black(sensors)) {
        out.requests.push_back(report_fire(sensors.pose.position()));
        m_reported = true;
        // The contract counts a report as the reporter's confirmation.
        m_confirm_requested = true;
    }
    if (view.fire_known && !view.confirmed && !m_confirm_requested) {
        out.requests.push_back(about_fire(ChainRequest::Kind::confirm_fire, view.fire));
        m_confirm_requested = true;
    }

    if (view.async_switched && view.in_r_async) {
        m_behaviour = Behaviour::navigate_to_fire;
        navigate_to_fire(sensors, view, out);
        return;
    }
    // Robots outside R_async keep exploring: they relay the chain to the others.
    const auto wheels = m_walk.step(sensors.proximity);
    out.actuation.left_speed = wheels.left;
    out.actuation.right_speed = wheels.right;
}

void Controller::navigate_to_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (!m_on_patch && sees_black(sensors)) {
        m_on_patch = true;
        m_ticks_left = m_params.on_patch_ticks;
    }
    if (m_on_patch && m_ticks_left == 0) {
        m_behaviour = Behaviour::at_fire;
        at_fire(sensors, view, out);
        return;
    }
    if (m_on_patch)
        --m_ticks_left;
    const auto wheels = m_navigator.step(sensors.pose, view.fire_location, sensors.proximity);
    out.actuation.left_speed = wheels.left;
    out.actuation.right_speed = wheels.right;
}

void Controller::at_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (!view.arrived && !m_arrival_requested) {
        out.requests.push_back(about_fire(ChainRequest::Kind::confirm_arrival, view.fire));
        m_arrival_requested = true;
    }
    // Only the extinguishers shoot; the other members of R_sync (and late arrivals) wait here.
    if (!view.sync_ready || !view.extinguisher || !view.trigger_time)
        return;
    const double now = static_cast<double>(sensors.tick) * m_params.tick;
    // A robot that learns of readiness after the trigger time shoots at once: late, but the
    // world decides whether enough robots shot together.
    if (now + same_instant < *view.trigger_time)
        return;
    m_behaviour = Behaviour::extinguish;
    extinguish(sensors, out);
}

void Controller::extinguish(const SensorReadings& sensors, ControllerOutput& out)
{
    // The first shooting tick always shoots: the world judges the S-GLBS by who starts in the
    // same tick. Afterwards a white patch under the sensors means the fire is out.
    if (m_ticks_shot >= m_params.shoot_ticks || (m_ticks_shot > 0 && sees_only_white(sensors))) {
        m_behaviour = Behaviour::done;
        return;
    }
    ++m_ticks_shot;
    out.actuation.water = true;
}

bool Controller::sees_black(const SensorReadings& sensors) const
{
    return std::ranges::any_of(sensors.ground, [&](double g) { return g < m_params.black_below; });
}

bool Controller::sees_only_white(const SensorReadings& sensors) const
{
    return std::ranges::none_of(sensors.ground, [&](double g) { return g < m_params.black_below; });
}

} // namespace swarm::controller
