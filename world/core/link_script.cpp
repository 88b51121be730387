#include "world/core/link_script.hpp"

namespace swarm::world {

LinkMask LinkScript::mask_at(Tick tick, const std::vector<bool>& alive) const
{
    LinkMask mask(alive.size());
    for (const auto& phase : phases) {
        if (tick < phase.from || tick > phase.to)
            continue;
        for (const auto& group : phase.groups)
            for (std::size_t i = 0; i < group.size(); ++i)
                for (std::size_t j = i + 1; j < group.size(); ++j) {
                    const RobotId a = group[i], b = group[j];
                    if (a != b && a < alive.size() && b < alive.size() && alive[a] && alive[b])
                        mask.link(a, b);
                }
        break;
    }
    return mask;
}

} // namespace swarm::world
