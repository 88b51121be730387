#pragma once
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/glbs_view.hpp"
#include "node/controller/navigator.hpp"
#include "node/controller/random_walk.hpp"

#include <optional>

namespace swarm::controller {

/// One robot's behaviour FSM for the fire scenario (paper, Sections 4.1-4.2): sensor readings and
/// the robot's own chain view in, actuation and chain requests out, once per tick.
///
///   detect_fire ──(A-GLBS switched, in R_async)──▶ navigate_to_fire ──(on the patch)──▶ at_fire
///   at_fire ──(S-GLBS ready, extinguisher, trigger reached)──▶ extinguish ──▶ done
///   navigate_to_fire, at_fire ──(no longer in R_async on the head)──▶ detect_fire
///
/// The robot acts on the chain it holds now: its role (member of R_async, of R_sync, extinguisher)
/// is read from each tick's view, so a reorg that takes its membership away sends it back to
/// exploring, and one that gives it back sends it to the fire again. Once shooting, it stays.
/// A request whose transaction is neither on the head chain nor waiting in the pool (a reorg
/// dropped it, or it reverted on the chain that included it) is sent again, as a wallet
/// rebroadcasts, while it is still needed.
///
/// Pure: no clock, no I/O; its randomness comes only from its seeded Rng. Its timers count its
/// own control steps; when to shoot is the trigger's business (node/trigger), read in the view.

class Controller {
public:
    struct Params {
        RandomWalk::Params walk;
        Navigator::Params navigate;
        double black_below = 0.5; ///< a ground reading below this is the fire patch
        /// Robot frame (x forward, y left), m: where the ground sensors are, to turn away from black.
        std::array<Vec2, ground_sensor_count> ground_sensors{Vec2{0.03, -0.009}, Vec2{0.03, 0.0}, Vec2{0.03, 0.009}};
        Tick on_patch_ticks = 5; ///< of driving on after the first black reading (turns not counted)
        Tick shoot_ticks = 10;   ///< water on for this long, unless the fire goes out first (0: never on)
        /// Ticks after sending a request before the same request may go out again, if by then its
        /// transaction is neither on the head chain nor pending.
        Tick resend_after = 40;
        /// Ticks of a full turn in place: a robot keeping off the patch that still sees black
        /// after turning this long is on it, and drives off instead; a member driving onto the
        /// patch turns away from robots in its way for at most this long, then stops.
        Tick full_turn_ticks = 17;
    };
    static Params params_from(const ScenarioConfig& config);

    Controller(const ScenarioConfig& config, RobotId id);

    /// One tick.
    ControllerOutput step(const SensorReadings& sensors, const GlbsView& view);
    Behaviour behaviour() const { return m_behaviour; }
    const Params& params() const { return m_params; }

private:
    void detect_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void navigate_to_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void at_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void extinguish(const SensorReadings& sensors, ControllerOutput& out);
    void leave_navigation();
    bool drive_onto_patch(const SensorReadings& sensors, Actuation& actuation);
    FrontObstacle patch_to_keep_off(const SensorReadings& sensors, const GlbsView& view);
    void request(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    bool due(const std::optional<Tick>& last_sent, Tick now) const;
    bool sees_black(const SensorReadings& sensors) const;
    bool sees_only_white(const SensorReadings& sensors) const;

    Params m_params;
    Behaviour m_behaviour = Behaviour::detect_fire;
    RandomWalk m_walk;
    Navigator m_navigator;
    std::optional<Vec2> m_sighting;     ///< where this robot saw a fire its chain did not know (what it reports)
    std::optional<Tick> m_report_sent;  ///< tick of its last report_fire request
    std::optional<Tick> m_confirm_sent; ///< tick of its last confirm_fire request
    std::optional<Tick> m_arrival_sent; ///< tick of its last confirm_arrival request
    bool m_on_patch = false;            ///< navigating: the ground sensors have seen black
    Tick m_ticks_left = 0;              ///< of driving onto the patch
    Tick m_turn_ticks = 0;              ///< driving onto the patch: turned away from robots so long
    bool m_turning = false;             ///< driving onto the patch: turning away from a robot
    bool m_turn_left = true;            ///< driving onto the patch: which way it turns
    Tick m_ticks_shot = 0;              ///< with the water on
    Tick m_black_ticks = 0;             ///< exploring: turning away from black for this long
    bool m_leaving_patch = false;       ///< exploring: on the patch, driving off it over black
};

} // namespace swarm::controller
