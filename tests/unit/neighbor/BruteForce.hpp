#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/core/Vec3.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace tdem::test {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

/// Every pair i < j with |x_i - x_j| < R_i + R_j + skin, found by trying all pairs: the
/// independent reference for the grid-based searches. Sorted by (i, j) by construction.
inline std::vector<Pair> bruteForcePairs(const Particles& p, double skin) {
    std::vector<Pair> pairs;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        for (std::uint32_t j = i + 1; j < p.size(); ++j) {
            const double cutoff = p.radius[i] + p.radius[j] + skin;
            if (norm2(p.position[i] - p.position[j]) < cutoff * cutoff) {
                pairs.emplace_back(i, j);
            }
        }
    }
    return pairs;
}

/// Polydisperse spheres (radii uniform in [0.5, 1.5] * radius) at uniform random positions in
/// the box [0, side]^3; overlaps are allowed (the searches must not care).
inline Particles randomCloud(std::size_t count, double radius, double side, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> coordinate(0.0, side);
    std::uniform_real_distribution<double> size(0.5 * radius, 1.5 * radius);
    Particles p;
    for (std::size_t k = 0; k < count; ++k) {
        p.add({coordinate(rng), coordinate(rng), coordinate(rng)}, size(rng));
    }
    return p;
}

} // namespace tdem::test
