#include "tdem/thermal/WallPath.hpp"

#include "tdem/core/Error.hpp"

#include <fmt/core.h>
#include <numeric>
#include <utility>
#include <vector>

namespace tdem {

namespace {

/// Disjoint sets of spheres: union by size, path halving (near-constant time per link).
class Components {
public:
    explicit Components(std::size_t count) : m_parent(count), m_size(count, 1) {
        std::iota(m_parent.begin(), m_parent.end(), std::size_t{0});
    }
    std::size_t root(std::size_t p) {
        while (m_parent[p] != p) {
            m_parent[p] = m_parent[m_parent[p]];
            p = m_parent[p];
        }
        return p;
    }
    void join(std::size_t a, std::size_t b) {
        a = root(a);
        b = root(b);
        if (a == b) {
            return;
        }
        if (m_size[a] < m_size[b]) {
            std::swap(a, b);
        }
        m_parent[b] = a;
        m_size[a] += m_size[b];
    }

private:
    std::vector<std::size_t> m_parent;
    std::vector<std::size_t> m_size;
};

void checkParticle(std::uint32_t p, std::size_t particle_count) {
    if (p >= particle_count) {
        throw Error(fmt::format("wallPath: link to sphere {} of {}", p, particle_count));
    }
}

} // namespace

WallPath wallPath(std::size_t particle_count, std::span<const std::uint32_t> pair_first,
                  std::span<const std::uint32_t> pair_second,
                  std::span<const std::uint32_t> wall_particle,
                  std::span<const std::uint16_t> wall_index, std::size_t first_wall,
                  std::size_t second_wall) {
    if (pair_first.size() != pair_second.size() || wall_particle.size() != wall_index.size()) {
        throw Error("wallPath: link arrays of different lengths");
    }
    Components components(particle_count);
    for (std::size_t l = 0; l < pair_first.size(); ++l) {
        checkParticle(pair_first[l], particle_count);
        checkParticle(pair_second[l], particle_count);
        components.join(pair_first[l], pair_second[l]);
    }
    // Bit 1: the sphere (or, at its root, its component) touches the first wall; bit 2: the
    // second. A sphere has at most one contact with a plane, but counting flags, not links, keeps
    // the counts right for any wall.
    std::vector<std::uint8_t> sphere(particle_count, 0);
    std::vector<std::uint8_t> component(particle_count, 0);
    for (std::size_t l = 0; l < wall_particle.size(); ++l) {
        const std::uint32_t p = wall_particle[l];
        checkParticle(p, particle_count);
        const std::uint8_t bit =
            wall_index[l] == first_wall ? 1 : (wall_index[l] == second_wall ? 2 : 0);
        sphere[p] |= bit;
        component[components.root(p)] |= bit;
    }
    WallPath path;
    for (std::size_t p = 0; p < particle_count; ++p) {
        path.touching_first += (sphere[p] & 1) != 0 ? 1 : 0;
        path.touching_second += (sphere[p] & 2) != 0 ? 1 : 0;
        path.connected += component[components.root(p)] == 3 ? 1 : 0;
    }
    return path;
}

} // namespace tdem
