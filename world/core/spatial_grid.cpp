#include "world/core/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::world {

namespace {
// Bounds memory for degenerate configs (a tiny cell in a huge arena); correctness never
// depends on the cell count, only the speed does.
constexpr std::size_t max_cells_per_side = 1024;
} // namespace

SpatialGrid::SpatialGrid(double half_extent, double cell_size) : m_origin(-half_extent)
{
    const double extent = 2.0 * std::max(half_extent, 0.0);
    const double wanted = cell_size > 0.0 ? std::ceil(extent / cell_size) : 1.0;
    m_cells_per_side = static_cast<std::size_t>(std::clamp(wanted, 1.0, static_cast<double>(max_cells_per_side)));
    m_cell_size = extent > 0.0 ? extent / static_cast<double>(m_cells_per_side) : 1.0;
    m_cell_begin.assign(m_cells_per_side * m_cells_per_side + 1, 0);
}

std::size_t SpatialGrid::cell_of(double coordinate) const
{
    const double cell = std::floor((coordinate - m_origin) / m_cell_size);
    if (!(cell > 0.0)) // also catches NaN
        return 0;
    return std::min(static_cast<std::size_t>(cell), m_cells_per_side - 1);
}

void SpatialGrid::rebuild(std::span<const Pose> poses)
{
    // Counting sort by cell: ids stay in increasing order inside each cell.
    const std::size_t cells = m_cells_per_side * m_cells_per_side;
    std::vector<std::size_t> cell_index(poses.size());
    std::fill(m_cell_begin.begin(), m_cell_begin.end(), 0);
    for (std::size_t id = 0; id < poses.size(); ++id) {
        cell_index[id] = cell_of(poses[id].y) * m_cells_per_side + cell_of(poses[id].x);
        ++m_cell_begin[cell_index[id] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
        m_cell_begin[c + 1] += m_cell_begin[c];
    m_ids.resize(poses.size());
    std::vector<std::size_t> fill(m_cell_begin.begin(), m_cell_begin.end() - 1);
    for (std::size_t id = 0; id < poses.size(); ++id)
        m_ids[fill[cell_index[id]]++] = static_cast<RobotId>(id);
}

void SpatialGrid::candidates(const Vec2& centre, double radius, std::vector<RobotId>& out) const
{
    const std::size_t x0 = cell_of(centre.x() - radius);
    const std::size_t x1 = cell_of(centre.x() + radius);
    const std::size_t y0 = cell_of(centre.y() - radius);
    const std::size_t y1 = cell_of(centre.y() + radius);
    for (std::size_t cy = y0; cy <= y1; ++cy) {
        for (std::size_t cx = x0; cx <= x1; ++cx) {
            const std::size_t c = cy * m_cells_per_side + cx;
            out.insert(out.end(), m_ids.begin() + static_cast<std::ptrdiff_t>(m_cell_begin[c]),
                       m_ids.begin() + static_cast<std::ptrdiff_t>(m_cell_begin[c + 1]));
        }
    }
}

} // namespace swarm::world
