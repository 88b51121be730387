#pragma once
// The swarm in Foxglove's own schemas, for the bridge's derived channels: a foxglove.SceneUpdate
// (JSON) that its 3D panel draws without setup, and the robots' chain heads for its Plot panel.
#include "SwarmPubSubTypes.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace swarm::monitor {

struct SceneShape {
    double body_radius = 0.035;
    std::optional<double> half_side; ///< the arena's; no walls without it (a run found by --domain)
};

/// The robots as spheres coloured by behaviour (launch/picture.py's colours) with their ids and
/// headings, the fire (dark while it burns), the walls and `links` (when given), at `ns`.
std::string scene_update(const swarm_msgs::WorldState& world, const swarm_msgs::Links* links, const SceneShape& shape,
                         std::uint64_t ns);

/// {"tick": T, "heights": [robot 0's, robot 1's, ...]}: -1 for a robot not heard yet, so that a
/// Plot panel draws /swarm/chain_heads.heights[K] for robot K.
std::string chain_heads(std::uint64_t tick, const std::map<std::uint32_t, std::uint64_t>& heights, std::size_t robots);

/// JSON Schemas of the two, as the channels advertise them.
extern const char* const scene_update_schema;
extern const char* const chain_heads_schema;

} // namespace swarm::monitor
