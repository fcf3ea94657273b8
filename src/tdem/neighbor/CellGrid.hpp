#pragma once

#include "tdem/core/Vec3.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace tdem {

/// Uniform grid of cubic cells over the bounding box of a point set, stored as a counting sort
/// (CSR): the points of cell c are cell_points[cell_start[c] .. cell_start[c+1]), ascending.
/// Any two points closer than `cell_size` are in the same or adjacent cells. When the box would
/// need more than a few cells per point the cells are enlarged (still correct, slower), so a
/// stray particle cannot blow up memory.
class CellGrid {
public:
    void build(std::span<const Vec3> points, double cell_size);

    /// Calls f(j) for every point j in the 27 cells around point i's cell (i included).
    template <class F>
    void forEachCandidate(std::uint32_t i, F&& f) const {
        const auto [cx, cy, cz] = m_point_cell_coords[i];
        for (int dz = -1; dz <= 1; ++dz) {
            const int z = cz + dz;
            if (z < 0 || z >= m_dims[2]) {
                continue;
            }
            for (int dy = -1; dy <= 1; ++dy) {
                const int y = cy + dy;
                if (y < 0 || y >= m_dims[1]) {
                    continue;
                }
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = cx + dx;
                    if (x < 0 || x >= m_dims[0]) {
                        continue;
                    }
                    const std::size_t c = cellIndex(x, y, z);
                    for (std::uint32_t k = m_cell_start[c]; k < m_cell_start[c + 1]; ++k) {
                        f(m_cell_points[k]);
                    }
                }
            }
        }
    }

    std::array<int, 3> dims() const noexcept { return m_dims; }
    double cellSize() const noexcept { return m_cell_size; }
    std::size_t cellCount() const noexcept {
        return m_cell_start.empty() ? 0 : m_cell_start.size() - 1;
    }

private:
    std::size_t cellIndex(int x, int y, int z) const noexcept {
        return (static_cast<std::size_t>(z) * m_dims[1] + y) * m_dims[0] + x;
    }

    std::array<int, 3> m_dims{0, 0, 0};
    double m_cell_size = 0.0;
    std::vector<std::uint32_t> m_cell_start;
    std::vector<std::uint32_t> m_cell_points;
    std::vector<std::array<int, 3>> m_point_cell_coords;
};

} // namespace tdem
