#include "world/core/line_of_sight.hpp"

#include "world/core/intersect.hpp"

namespace swarm::world {

namespace {

bool clear_line_of_sight(RobotId a, RobotId b, std::span<const Pose> poses, const SpatialGrid& grid, double body_radius,
                         std::vector<RobotId>& scratch)
{
    const Vec2 pa = poses[a].position();
    const Vec2 pb = poses[b].position();
    // Every point of the segment is within |ab|/2 of its midpoint, so any body touching the
    // segment has its centre within |ab|/2 + radius of the midpoint.
    const Vec2 mid = 0.5 * (pa + pb);
    scratch.clear();
    grid.candidates(mid, 0.5 * (pb - pa).norm() + body_radius, scratch);
    for (const RobotId k : scratch) {
        if (k == a || k == b)
            continue;
        if (segment_hits_disc(pa, pb, poses[k].position(), body_radius))
            return false;
    }
    return true;
}

} // namespace

LinkMask compute_links(std::span<const Pose> poses, const std::vector<bool>& alive, const SpatialGrid& grid,
                       const CommConfig& comm, double body_radius)
{
    LinkMask mask(poses.size());
    const double range2 = comm.range * comm.range;
    std::vector<RobotId> nearby;
    std::vector<RobotId> scratch;
    for (RobotId i = 0; i < poses.size(); ++i) {
        if (!alive[i])
            continue;
        nearby.clear();
        grid.candidates(poses[i].position(), comm.range, nearby);
        for (const RobotId j : nearby) {
            if (j <= i || !alive[j])
                continue;
            if ((poses[j].position() - poses[i].position()).squaredNorm() > range2)
                continue;
            if (comm.line_of_sight && !clear_line_of_sight(i, j, poses, grid, body_radius, scratch))
                continue;
            mask.link(i, j);
        }
    }
    return mask;
}

} // namespace swarm::world
