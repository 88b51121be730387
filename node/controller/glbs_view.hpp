#pragma once
// What the controller knows of the GLBS from its own chain (its head's contract state), and
// what it may ask the chain to do. Plain values: the controller never sees the chain library.
#include "common/robot_io.hpp"

#include <optional>
#include <vector>

namespace swarm::controller {

/// The first fire as this robot's chain shows it (all false until a report is on its chain).
struct GlbsView {
    bool fire_known = false;
    std::uint32_t fire = 0;       ///< the fire's id in the contract
    Vec2 fire_location{0.0, 0.0}; ///< m, common frame (the reporter's position at detection)
    bool confirmed = false;       ///< this robot's report or confirmation is on its chain
    bool async_switched = false;  ///< the A-GLBS switch is on
    bool in_r_async = false;      ///< this robot is in R_async
    bool arrived = false;         ///< this robot's arrival confirmation is on its chain
    bool sync_ready = false;      ///< the S-GLBS is ready
    bool in_r_sync = false;
    bool extinguisher = false;    ///< this robot is one of the first R_est arrivals
    bool triggered = false;       ///< the S-GLBS trigger is reached (node/trigger/trigger.hpp)
    bool report_pending = false;  ///< a report_fire transaction of this robot waits in its pool (not on its head chain)
    bool confirm_pending = false; ///< likewise a confirm_fire
    bool arrival_pending = false; ///< likewise a confirm_arrival
    friend bool operator==(const GlbsView&, const GlbsView&) = default;
};

/// A transaction the controller asks its chain node to send.
struct ChainRequest {
    enum class Kind { report_fire, confirm_fire, confirm_arrival };
    Kind kind = Kind::report_fire;
    Vec2 location{0.0, 0.0}; ///< report_fire: where the fire was seen (m, common frame)
    std::uint32_t fire = 0;  ///< confirm_fire / confirm_arrival
    friend bool operator==(const ChainRequest&, const ChainRequest&) = default;
};

struct ControllerOutput {
    Actuation actuation;
    std::vector<ChainRequest> requests;
};

} // namespace swarm::controller
