#pragma once
// A uniform grid over the arena that lists which robots may lie near a point, so that sensing,
// links and collisions cost O(N) rather than O(N²) per tick.
#include "common/geometry.hpp"
#include "common/robot_io.hpp"

#include <span>
#include <vector>

namespace swarm::world {

class SpatialGrid {
public:
    SpatialGrid() = default;
    /// Covers [−half_extent, half_extent]²; points outside are filed in the border cells.
    SpatialGrid(double half_extent, double cell_size);

    /// Files every pose under its cell (index in `poses` = robot id).
    void rebuild(std::span<const Pose> poses);

    /// Appends to `out` the ids of every robot that may be within `radius` of `centre`
    /// (a superset; callers test the exact distance). Order: by cell, then by id.
    void candidates(const Vec2& centre, double radius, std::vector<RobotId>& out) const;

private:
    std::size_t cell_of(double coordinate) const;

    double m_origin = 0.0;
    double m_cell_size = 1.0;
    std::size_t m_cells_per_side = 1;
    // Compressed layout: the ids of cell c are m_ids[m_cell_begin[c] .. m_cell_begin[c + 1]).
    std::vector<std::size_t> m_cell_begin;
    std::vector<RobotId> m_ids;
};

} // namespace swarm::world
