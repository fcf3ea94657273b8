#include "tdem/neighbor/CellGrid.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tdem {

void CellGrid::build(std::span<const Vec3> points, double cell_size) {
    if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
        throw Error("cell grid: cell size must be positive and finite");
    }
    Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
            std::numeric_limits<double>::max()};
    Vec3 hi = -lo;
    for (const Vec3& p : points) {
        if (!isFinite(p)) {
            throw Error("cell grid: a particle position is not finite");
        }
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    if (points.empty()) {
        lo = hi = Vec3{};
    }
    // At most ~4 cells per point (and at least one cell): the grid stays O(N) whatever the spread.
    const double max_cells = 4.0 * static_cast<double>(std::max<std::size_t>(points.size(), 8));
    // Pad the cell by the rounding error of (x - lo) / size: without it two points a hair closer
    // than cell_size can land two cells apart when each sits just below a cell face.
    const double eps = std::numeric_limits<double>::epsilon();
    const double magnitude = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                                       std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    double size = cell_size * (1.0 + 4.0 * eps) + 8.0 * eps * magnitude;
    const Vec3 extent = hi - lo;
    if (!isFinite(extent)) {
        // Coordinates near +-1.8e308 apart: no cell size would ever fit the loop below.
        throw Error("cell grid: the particle positions span more than the largest double");
    }
    for (;;) {
        const double cells = std::floor(extent.x / size + 1.0) * std::floor(extent.y / size + 1.0) *
                             std::floor(extent.z / size + 1.0);
        if (cells <= max_cells) {
            break;
        }
        size *= 1.25;
    }
    m_cell_size = size;
    m_dims = {static_cast<int>(extent.x / size) + 1, static_cast<int>(extent.y / size) + 1,
              static_cast<int>(extent.z / size) + 1};
    const std::size_t n_cells = static_cast<std::size_t>(m_dims[0]) * m_dims[1] * m_dims[2];

    m_point_cell_coords.resize(points.size());
    m_cell_start.assign(n_cells + 1, 0);
    std::vector<std::uint32_t> point_cell(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 r = points[i] - lo;
        const std::array<int, 3> c{std::min(static_cast<int>(r.x / size), m_dims[0] - 1),
                                   std::min(static_cast<int>(r.y / size), m_dims[1] - 1),
                                   std::min(static_cast<int>(r.z / size), m_dims[2] - 1)};
        m_point_cell_coords[i] = c;
        point_cell[i] = static_cast<std::uint32_t>(cellIndex(c[0], c[1], c[2]));
        ++m_cell_start[point_cell[i] + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) {
        m_cell_start[c + 1] += m_cell_start[c];
    }
    m_cell_points.resize(points.size());
    std::vector<std::uint32_t> fill(m_cell_start.begin(), m_cell_start.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
        m_cell_points[fill[point_cell[i]]++] = static_cast<std::uint32_t>(i);
    }
}

} // namespace tdem
