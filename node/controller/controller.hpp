#pragma once
#include "common/robot_io.hpp"
#include "config/scenario.hpp"
#include "node/controller/glbs_view.hpp"
#include "node/controller/navigator.hpp"
#include "node/controller/random_walk.hpp"

namespace swarm::controller {

/// One robot's behaviour FSM for the fire scenario (paper, Sections 4.1-4.2): sensor readings and
/// the robot's own chain view in, actuation and chain requests out, once per tick.
///
///   detect_fire ──(A-GLBS switched, in R_async)──▶ navigate_to_fire ──(on the patch)──▶ at_fire
///   at_fire ──(S-GLBS ready, extinguisher, trigger time reached)──▶ extinguish ──▶ done
///
/// Pure: no clock, no I/O; its randomness comes only from its seeded Rng.
class Controller {
public:
    struct Params {
        RandomWalk::Params walk;
        Navigator::Params navigate;
        double tick = 0.1;           ///< s of sim time per tick
        double black_below = 0.5;    ///< a ground reading below this is the fire patch
        Tick on_patch_ticks = 5;     ///< driving on after the first black reading, to be on the patch
        Tick shoot_ticks = 10;       ///< water on for this long, unless the fire goes out first (0: never on)
    };
    static Params params_from(const ScenarioConfig& config);

    Controller(const ScenarioConfig& config, RobotId id);

    ControllerOutput step(const SensorReadings& sensors, const GlbsView& view);
    Behaviour behaviour() const { return m_behaviour; }
    const Params& params() const { return m_params; }

private:
    void detect_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void navigate_to_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void at_fire(const SensorReadings& sensors, const GlbsView& view, ControllerOutput& out);
    void extinguish(const SensorReadings& sensors, ControllerOutput& out);
    bool sees_black(const SensorReadings& sensors) const;
    bool sees_only_white(const SensorReadings& sensors) const;

    Params m_params;
    Behaviour m_behaviour = Behaviour::detect_fire;
    RandomWalk m_walk;
    Navigator m_navigator;
    bool m_reported = false;           ///< report_fire requested
    bool m_confirm_requested = false;  ///< confirm_fire requested (or made moot by a report)
    bool m_arrival_requested = false;  ///< confirm_arrival requested
    bool m_on_patch = false;           ///< navigating: the ground sensors have seen black
    Tick m_ticks_left = 0;             ///< of driving onto the patch
    Tick m_ticks_shot = 0;             ///< with the water on
};

} // namespace swarm::controller
