#pragma once
// Views of the chain and a tick-by-tick driver for one controller, shared by the controller tests.
#include "node/controller/controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarm::controller::test {

using Kind = ChainRequest::Kind;
using Ground = std::array<double, ground_sensor_count>;
using Proximity = std::array<double, proximity_sensor_count>;

inline constexpr Ground white{1.0, 1.0, 1.0};
inline constexpr Ground black{0.0, 0.0, 0.0};
inline constexpr Ground edge{1.0, 0.3, 1.0};       // only the middle sensor is over the patch
inline constexpr Ground left_edge{1.0, 1.0, 0.2};  // only the left sensor (y > 0) is over it
inline constexpr Ground right_edge{0.2, 1.0, 1.0}; // only the right sensor (y < 0) is over it
inline constexpr std::uint32_t fire_id = 3;

inline GlbsView fire_known(bool confirmed = true)
{
    GlbsView v;
    v.fire_known = true;
    v.fire = fire_id;
    v.fire_location = Vec2{0.8, 0.5};
    v.confirmed = confirmed;
    return v;
}

inline GlbsView switched(bool in_r_async = true)
{
    auto v = fire_known();
    v.async_switched = true;
    v.in_r_async = in_r_async;
    return v;
}

inline GlbsView ready(bool triggered = true, bool extinguisher = true)
{
    auto v = switched();
    v.arrived = true;
    v.sync_ready = true;
    v.in_r_sync = true;
    v.extinguisher = extinguisher;
    v.triggered = triggered;
    return v;
}

/// `view` with every transaction of this robot waiting in its pool.
inline GlbsView pending(GlbsView view)
{
    view.report_pending = true;
    view.confirm_pending = true;
    view.arrival_pending = true;
    return view;
}

inline std::size_t count(const std::vector<ChainRequest>& requests, Kind kind)
{
    return static_cast<std::size_t>(
        std::ranges::count_if(requests, [&](const ChainRequest& r) { return r.kind == kind; }));
}

/// Drives one controller tick by tick, collecting every request it makes.
class Script {
public:
    explicit Script(RobotId id = 0, ScenarioConfig config = {}) : m_controller(config, id) {}

    ControllerOutput step(const GlbsView& view, const Ground& ground = white, const Pose& pose = {},
                          const Proximity& proximity = {})
    {
        SensorReadings s;
        s.tick = m_tick++;
        s.pose = pose;
        s.ground = ground;
        s.proximity = proximity;
        auto out = m_controller.step(s, view);
        m_requests.insert(m_requests.end(), out.requests.begin(), out.requests.end());
        return out;
    }
    void run(Tick ticks, const GlbsView& view, const Ground& ground = white)
    {
        for (Tick k = 0; k < ticks; ++k)
            step(view, ground);
    }
    /// From exploring to at_fire: the switch, black ground, then on_patch_ticks of driving on.
    void arrive(const GlbsView& view = switched())
    {
        step(view, black);
        run(params().on_patch_ticks, view, black);
        ASSERT_EQ(behaviour(), Behaviour::at_fire);
    }

    Tick tick() const { return m_tick; }
    void skip_to(Tick t) { m_tick = t; }
    Behaviour behaviour() const { return m_controller.behaviour(); }
    const Controller::Params& params() const { return m_controller.params(); }
    const std::vector<ChainRequest>& requests() const { return m_requests; }
    std::size_t count(Kind kind) const { return test::count(m_requests, kind); }

private:
    Controller m_controller;
    Tick m_tick = 0;
    std::vector<ChainRequest> m_requests;
};

} // namespace swarm::controller::test
