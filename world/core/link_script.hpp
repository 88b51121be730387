#pragma once
// A scripted link mask for tests and experiments: in each phase (a range of ticks) the robots
// of one group are all linked to one another and to nobody else, whatever their positions.
// Lets a test hold partitions and merges exactly where it wants them.
#include "world/core/link_mask.hpp"

#include <limits>
#include <vector>

namespace swarm::world {

struct LinkScript {
    struct Phase {
        Tick from = 0;                              ///< first tick
        Tick to = std::numeric_limits<Tick>::max(); ///< last tick, inclusive
        std::vector<std::vector<RobotId>> groups;   ///< robots in no group have no links
    };
    std::vector<Phase> phases; ///< the first phase containing a tick applies; none: no links

    /// The mask at `tick` for `alive` robots (a dead robot has no links, as in the real mask).
    LinkMask mask_at(Tick tick, const std::vector<bool>& alive) const;
};

} // namespace swarm::world
