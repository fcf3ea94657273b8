#include "tdem/neighbor/NeighborList.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace tdem {
namespace {

Vec3 wallAnchor(const Wall& wall) noexcept {
    if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
        return plane->point;
    }
    return {};
}

} // namespace

void NeighborList::build(const Particles& particles, const Walls& walls_in, double skin,
                         double reach) {
    if (!(skin > 0.0)) {
        throw Error("neighbour list: the skin must be positive");
    }
    if (!(reach >= 0.0) || !std::isfinite(reach)) {
        throw Error("neighbour list: the reach must be finite and >= 0");
    }
    m_skin = skin;
    m_reach = reach;
    buildPairs(particles);
    m_blocks.build(row_start, neighbor, m_block_size);
    releaseScratch();
    buildWalls(particles, walls_in);
    m_moved = 0.0;
    m_extent = 0.0;
    for (const Vec3& x : particles.position) {
        m_extent = std::max({m_extent, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    }
    m_reference_wall_points.resize(walls_in.size());
    for (std::size_t w = 0; w < walls_in.size(); ++w) {
        m_reference_wall_points[w] = wallAnchor(walls_in.walls[w]);
    }
    ++m_builds;
}

bool NeighborList::needsRebuild(std::size_t particle_count, const Walls& walls_in) const noexcept {
    if (row_start.size() != particle_count + 1 ||
        m_reference_wall_points.size() != walls_in.size()) {
        return true;
    }
    const double max_move = m_moved;
    if (2.0 * max_move > m_skin) {
        return true;
    }
    for (std::size_t w = 0; w < walls_in.size(); ++w) {
        const double wall_move = norm(wallAnchor(walls_in.walls[w]) - m_reference_wall_points[w]);
        if (max_move + wall_move > m_skin) {
            return true;
        }
    }
    return false;
}

void NeighborList::buildPairs(const Particles& particles) {
    const std::size_t n = particles.size();
    m_old_row_start.swap(row_start);
    m_old_neighbor.swap(neighbor);
    m_old_history.swap(history);
    const bool has_old = m_old_row_start.size() == n + 1;

    double max_radius = 0.0;
    for (const double r : particles.radius) {
        max_radius = std::max(max_radius, r);
    }
    // skin + 0.0 is skin exactly: without a reach the list is the vacuum one, bit for bit.
    const double skin = m_skin + m_reach;
    m_grid.build(particles.position, 2.0 * max_radius + skin);

    const auto& x = particles.position;
    const auto& radius = particles.radius;
    auto is_neighbor = [&](std::uint32_t i, std::uint32_t j) {
        const double cutoff = radius[i] + radius[j] + skin;
        return j > i && norm2(x[i] - x[j]) < cutoff * cutoff;
    };
    // Ghosts (after the local particles) get empty rows: a pair of two ghosts is their owners'
    // business, and a local particle's pair with a ghost lies in the local particle's row.
    const std::size_t local = particles.localCount();

    row_start.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < local; ++i) {
        std::uint32_t count = 0;
        m_grid.forEachCandidate(static_cast<std::uint32_t>(i), [&](std::uint32_t j) {
            count += is_neighbor(static_cast<std::uint32_t>(i), j) ? 1 : 0;
        });
        row_start[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i) {
        row_start[i + 1] += row_start[i];
    }
    neighbor.resize(row_start[n]);
    history.assign(row_start[n], TangentialHistory{});

#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < local; ++i) {
        const auto ui = static_cast<std::uint32_t>(i);
        std::uint32_t k = row_start[i];
        m_grid.forEachCandidate(ui, [&](std::uint32_t j) {
            if (is_neighbor(ui, j)) {
                neighbor[k++] = j;
            }
        });
        std::sort(neighbor.begin() + row_start[i], neighbor.begin() + row_start[i + 1]);
        if (!has_old) {
            continue;
        }
        // Both rows are ascending in j: merge to carry the history of pairs still listed.
        std::uint32_t old_k = m_old_row_start[i];
        const std::uint32_t old_end = m_old_row_start[i + 1];
        for (std::uint32_t e = row_start[i]; e < row_start[i + 1] && old_k < old_end; ++e) {
            while (old_k < old_end && m_old_neighbor[old_k] < neighbor[e]) {
                ++old_k;
            }
            if (old_k < old_end && m_old_neighbor[old_k] == neighbor[e]) {
                history[e] = m_old_history[old_k];
            }
        }
    }
}

void NeighborList::permute(std::span<const std::uint32_t> order) {
    const std::size_t n = order.size();
    std::vector<std::uint32_t> new_index(n);
    for (std::uint32_t k = 0; k < n; ++k) {
        new_index[order[k]] = k;
    }
    if (row_start.size() == n + 1) {
        // Each old entry (i, j > i) goes to row min(i', j') of the new labels.
        // The new rows go into the build's scratch arrays, which are then swapped in.
        std::vector<std::uint32_t>& start = m_old_row_start;
        start.assign(n + 1, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            for (std::uint32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
                ++start[std::min(new_index[i], new_index[neighbor[e]]) + 1];
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            start[i + 1] += start[i];
        }
        std::vector<std::uint32_t>& new_neighbor = m_old_neighbor;
        std::vector<TangentialHistory>& new_history = m_old_history;
        new_neighbor.resize(neighbor.size());
        new_history.resize(history.size());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t i = 0; i < n; ++i) {
            for (std::uint32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
                const std::uint32_t a = new_index[i];
                const std::uint32_t b = new_index[neighbor[e]];
                TangentialHistory h = history[e];
                if (b < a) {
                    h.spring_force = -h.spring_force;
                }
                const std::uint32_t k = fill[std::min(a, b)]++;
                new_neighbor[k] = std::max(a, b);
                new_history[k] = h;
            }
        }
        // Rows hold a dozen entries at most: insertion sort by neighbour, history alongside.
        for (std::size_t r = 0; r < n; ++r) {
            for (std::uint32_t e = start[r] + 1; e < start[r + 1]; ++e) {
                for (std::uint32_t k = e; k > start[r] && new_neighbor[k - 1] > new_neighbor[k];
                     --k) {
                    std::swap(new_neighbor[k - 1], new_neighbor[k]);
                    std::swap(new_history[k - 1], new_history[k]);
                }
            }
        }
        row_start.swap(start);
        neighbor.swap(new_neighbor);
        history.swap(new_history);
        m_blocks.build(row_start, neighbor, m_block_size);
        releaseScratch();
    }
    for (WallEntries& entries : walls) {
        const std::size_t count = entries.particle.size();
        std::vector<std::uint32_t> by_new(count);
        for (std::uint32_t k = 0; k < count; ++k) {
            by_new[k] = k;
        }
        std::sort(by_new.begin(), by_new.end(), [&](std::uint32_t a, std::uint32_t b) {
            return new_index[entries.particle[a]] < new_index[entries.particle[b]];
        });
        WallEntries sorted;
        sorted.particle.reserve(count);
        sorted.history.reserve(count);
        for (const std::uint32_t k : by_new) {
            sorted.particle.push_back(new_index[entries.particle[k]]);
            sorted.history.push_back(entries.history[k]);
        }
        entries = std::move(sorted);
    }
}

void NeighborList::releaseScratch() {
    // The previous rows are needed only while a build merges their histories (or a permutation
    // fills the new rows): between builds they would be a third of the list's memory. A build
    // allocates them afresh; builds come thousands of steps apart.
    std::vector<std::uint32_t>().swap(m_old_row_start);
    std::vector<std::uint32_t>().swap(m_old_neighbor);
    std::vector<TangentialHistory>().swap(m_old_history);
}

void NeighborList::buildWalls(const Particles& particles, const Walls& walls_in) {
    walls.resize(walls_in.size());
    // Local particles only: a ghost's wall contact is its owner's (and in the owner's wall force).
    const std::size_t n = particles.localCount();
    for (std::size_t w = 0; w < walls_in.size(); ++w) {
        WallEntries& entries = walls[w];
        std::vector<std::uint32_t> old_particle;
        std::vector<TangentialHistory> old_history;
        old_particle.swap(entries.particle);
        old_history.swap(entries.history);
        std::size_t old_k = 0;
        for (std::uint32_t p = 0; p < n; ++p) {
            const WallContactGeometry g =
                walls_in.walls[w].contact(particles.position[p], particles.radius[p]);
            if (g.overlap <= -(m_skin + m_reach)) {
                continue;
            }
            while (old_k < old_particle.size() && old_particle[old_k] < p) {
                ++old_k;
            }
            const bool carried = old_k < old_particle.size() && old_particle[old_k] == p;
            entries.particle.push_back(p);
            entries.history.push_back(carried ? old_history[old_k] : TangentialHistory{});
        }
    }
}

} // namespace tdem

namespace tdem {

namespace {
template <class T>
std::size_t heapBytes(const std::vector<T>& v) noexcept {
    return v.capacity() * sizeof(T);
}
} // namespace

std::size_t NeighborList::memoryBytes() const noexcept {
    std::size_t bytes = heapBytes(row_start) + heapBytes(neighbor) + heapBytes(history) +
                        heapBytes(walls) + heapBytes(m_reference_wall_points) +
                        m_blocks.memoryBytes() + heapBytes(m_old_row_start) +
                        heapBytes(m_old_neighbor) + heapBytes(m_old_history);
    for (const WallEntries& w : walls) {
        bytes += heapBytes(w.particle) + heapBytes(w.history);
    }
    return bytes;
}

} // namespace tdem
