#include "node/controller/controller.hpp"

#include "node/controller/avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::controller {

namespace {

// Tunables the config does not carry, in physical units so they keep their meaning if the tick
// changes.
constexpr double shoot_duration = 1.0; // s of water
// m driven on past the patch's edge (the ground sensors sit 3 cm ahead of the centre): two thirds
// of the 0.3 m radius, so members stop well inside and leave the rim, where the later ones come in,
// free. Measured with swarm-sim on 20 seeds of 14 m² at density 4 with R_est 8, ΔR_sync 4,
// ΔR_async 2 (14 members crowding in): the S-GLBS got ready in 15/20 runs at 5 cm, 15 at 10 cm
// and 20 at 15, 20 and 25 cm (median navigation time 105, 85, 88, 71 and 82 s).
constexpr double on_patch_distance = 0.20;
// Block periods before a request whose transaction is neither on the head chain nor pending goes
// out again. A reorg hands its abandoned transactions back to the pool in the same step, so the
// bound is not for that: it covers a transaction in flight between the pool and a block, and a
// competing block of the same height, which the next in-turn block (one period later) usually
// decides. After two periods, one still missing was dropped or reverted. Shorter would double
// requests while a block is being agreed on; longer delays a robot whose transaction reverted.
constexpr double resend_periods = 2.0;
// While driving onto the patch, the wheel on the side that sees black turns at this fraction of
// the other: a curve of about 8 cm radius for the e-puck, so a robot that meets the rim at a slant
// turns into the patch instead of running along its edge.
constexpr double drive_in_inner_wheel = 0.5;

Tick to_ticks(double seconds, double tick) { return static_cast<Tick>(std::llround(seconds / tick)); }

/// What this robot's head chain makes it: a member of R_async, navigating to the fire.
bool in_r_async(const GlbsView& view) { return view.async_switched && view.in_r_async; }

std::optional<Tick> latest(const std::optional<Tick>& a, const std::optional<Tick>& b)
{
    if (!a)
        return b;
    if (!b)
        return a;
    return std::max(*a, *b);
}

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
    p.ground_sensors = config.robot.ground_sensors;
    p.on_patch_ticks = to_ticks(on_patch_distance / config.robot.cruise_speed, config.clock.tick);
    p.shoot_ticks = to_ticks(shoot_duration, config.clock.tick);
    p.resend_after = to_ticks(resend_periods * config.chain.period, config.clock.tick);
    // Both wheels at cruise speed in opposite directions turn at 2v / wheel base.
    const double full_turn = std::numbers::pi * config.robot.wheel_base / config.robot.cruise_speed;
    p.full_turn_ticks = static_cast<Tick>(std::ceil(full_turn / config.clock.tick));
    return p;
}

Controller::Controller(const ScenarioConfig& config, RobotId id)
    : m_params(params_from(config)), m_walk(m_params.walk, Rng(config.seed, rng_stream::controller_base + id)),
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
    // A robot that shoots has nothing left to ask.
    if (m_behaviour != Behaviour::extinguish && m_behaviour != Behaviour::done)
        request(sensors, view, out);
    out.actuation.behaviour = m_behaviour;
    return out;
}

void Controller::detect_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (in_r_async(view)) {
        m_behaviour = Behaviour::navigate_to_fire;
        navigate_to_fire(sensors, view, out);
        return;
    }
    // Robots outside R_async keep exploring: they relay the chain to the others.
    const auto wheels = m_walk.step(sensors.proximity, patch_to_keep_off(sensors, view));
    out.actuation.left_speed = wheels.left;
    out.actuation.right_speed = wheels.right;
}

FrontObstacle Controller::patch_to_keep_off(const SensorReadings& sensors, const GlbsView& view)
{
    // Once its chain knows the fire, an explorer keeps off the patch as off an obstacle: the rim
    // is where the members of R_async must stop, and an explorer parked on it blocks them. A fire
    // the chain does not know it drives onto: seeing the patch is how it is reported.
    if (!view.fire_known || !sees_black(sensors)) {
        m_black_ticks = 0;
        m_leaving_patch = false;
        return {};
    }
    if (m_leaving_patch)
        return {};
    // Black all round: it is on the patch (it left navigation there), so turning cannot free
    // the way; it drives off over the black.
    if (m_black_ticks >= m_params.full_turn_ticks) {
        m_leaving_patch = true;
        return {};
    }
    ++m_black_ticks;
    return black_ahead(sensors.ground, m_params.ground_sensors, m_params.black_below);
}

void Controller::navigate_to_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (!in_r_async(view)) {
        leave_navigation();
        detect_fire(sensors, view, out);
        return;
    }
    if (!m_on_patch && sees_black(sensors)) {
        m_on_patch = true;
        m_ticks_left = m_params.on_patch_ticks;
        m_turn_ticks = 0;
        m_turning = false;
    }
    if (m_on_patch) {
        if (drive_onto_patch(sensors, out.actuation)) {
            m_behaviour = Behaviour::at_fire;
            at_fire(sensors, view, out);
        }
        return;
    }
    const auto wheels = m_navigator.step(sensors.pose, view.fire_location, sensors.proximity);
    out.actuation.left_speed = wheels.left;
    out.actuation.right_speed = wheels.right;
}

bool Controller::drive_onto_patch(const SensorReadings& sensors, Actuation& actuation)
{
    // The ground sensors have seen black, so the body is at the patch, and turning in place keeps
    // it there. It drives in on_patch_ticks; a robot in the way it turns away from, sweeping back
    // to black if the turn took its sensors off the patch, for at most one full turn in all (a
    // member that stopped where it met another would wall the rim off). It stops early where the
    // sensors see only white ahead: it met the rim at a slant and is about to leave the patch.
    const double v = m_params.walk.cruise_speed;
    const auto obstacle = front_obstacle(sensors.proximity, m_params.navigate.proximity_angles);
    const bool blocked = obstacle.nearest > m_params.navigate.avoid_threshold;
    if (m_ticks_left == 0)
        return true;
    if (blocked || (m_turning && sees_only_white(sensors))) {
        if (!m_turning) {
            m_turning = true;
            m_turn_left = obstacle.push_left >= 0.0;
        }
        if (++m_turn_ticks > m_params.full_turn_ticks)
            return true;
        actuation.left_speed = m_turn_left ? -v : v;
        actuation.right_speed = m_turn_left ? v : -v;
        return false;
    }
    m_turning = false;
    if (sees_only_white(sensors))
        return true;
    --m_ticks_left;
    // Black on one side only: the patch lies that way (black_ahead pushes away from it).
    const double push_left = black_ahead(sensors.ground, m_params.ground_sensors, m_params.black_below).push_left;
    actuation.left_speed = push_left < 0.0 ? drive_in_inner_wheel * v : v;
    actuation.right_speed = push_left > 0.0 ? drive_in_inner_wheel * v : v;
    return false;
}

void Controller::leave_navigation()
{
    // Back to exploring as a robot that never navigated: a later head that makes it a member
    // again sends it to the fire from wherever it is then.
    m_behaviour = Behaviour::detect_fire;
    m_navigator.reset();
    m_on_patch = false;
    m_ticks_left = 0;
    m_turn_ticks = 0;
    m_turning = false;
    m_black_ticks = 0;
    m_leaving_patch = false;
}

void Controller::at_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    if (!in_r_async(view)) {
        leave_navigation();
        detect_fire(sensors, view, out);
        return;
    }
    // Only the extinguishers shoot; the other members of R_sync (and late arrivals) wait here.
    // A robot that arrives after the trigger shoots at once: late, but the world decides
    // whether enough robots shot together.
    if (!view.sync_ready || !view.extinguisher || !view.triggered)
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

void Controller::request(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out)
{
    // Each request is sent while it is needed, its fact is not on the head chain and no
    // transaction for it waits in the pool: at once the first time, then at most every
    // resend_after ticks (its transaction was dropped by a reorg, or reverted on its chain).
    const Tick now = sensors.tick;
    if (!view.fire_known && !m_sighting && sees_black(sensors))
        m_sighting = sensors.pose.position();
    if (m_sighting && !view.fire_known && !view.report_pending && due(m_report_sent, now)) {
        out.requests.push_back(report_fire(*m_sighting));
        m_report_sent = now;
    }
    // The contract counts a report as the reporter's confirmation (a report of a fire already
    // reported confirms it), so a report sent or pending stands for one. After the switch a
    // confirmation would revert (switch_already_on).
    if (view.fire_known && !view.confirmed && !view.async_switched && !view.confirm_pending && !view.report_pending &&
        due(latest(m_confirm_sent, m_report_sent), now)) {
        out.requests.push_back(about_fire(ChainRequest::Kind::confirm_fire, view.fire));
        m_confirm_sent = now;
    }
    // Once the S-GLBS is ready an arrival would revert (already_ready).
    if (m_behaviour == Behaviour::at_fire && in_r_async(view) && !view.arrived && !view.sync_ready &&
        !view.arrival_pending && due(m_arrival_sent, now)) {
        out.requests.push_back(about_fire(ChainRequest::Kind::confirm_arrival, view.fire));
        m_arrival_sent = now;
    }
}

bool Controller::due(const std::optional<Tick>& last_sent, Tick now) const
{
    return !last_sent || now >= *last_sent + m_params.resend_after;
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
