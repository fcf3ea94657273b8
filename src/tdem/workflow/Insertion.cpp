#include "tdem/workflow/Insertion.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <numbers>
#include <random>
#include <unordered_map>
#include <vector>

namespace tdem {

void insertRandomSpheres(Particles& particles, std::size_t count, double radius,
                         const InsertionRegion& region, std::uint64_t seed, std::uint16_t material,
                         double temperature) {
    const std::vector<double> radii(count, radius);
    const std::vector<std::uint16_t> materials(count, material);
    insertRandomSpheres(particles, radii, materials, region, seed, temperature);
}

void insertRandomSpheres(Particles& particles, std::span<const double> radii,
                         std::span<const std::uint16_t> materials, const InsertionRegion& region,
                         std::uint64_t seed, double temperature) {
    const std::size_t count = radii.size();
    if (materials.size() != count) {
        throw Error(fmt::format("insertion: {} radii but {} materials", count, materials.size()));
    }
    if (count == 0) {
        return;
    }
    const double largest = *std::max_element(radii.begin(), radii.end());
    const double smallest = *std::min_element(radii.begin(), radii.end());
    if (!(smallest > 0.0) || region.cylinder_radius - largest <= 0.0 ||
        region.z_max - region.z_min < 2.0 * largest) {
        throw Error(fmt::format("insertion: spheres of radius {} m do not fit in the region "
                                "(cylinder radius {} m, height {} m)",
                                smallest > 0.0 ? largest : smallest, region.cylinder_radius,
                                region.z_max - region.z_min));
    }
    // Hash grid of cell size 2 R_max: an overlapping sphere is in one of the 27 cells around.
    double cell = 2.0 * largest;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        cell = std::max(cell, 2.0 * particles.radius[i]);
    }
    auto key = [&](const Vec3& x) {
        const auto ix = static_cast<std::int64_t>(std::floor(x.x / cell)) + (1 << 20);
        const auto iy = static_cast<std::int64_t>(std::floor(x.y / cell)) + (1 << 20);
        const auto iz = static_cast<std::int64_t>(std::floor(x.z / cell));
        return (iz << 42) | (iy << 21) | ix;
    };
    std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        grid[key(particles.position[i])].push_back(i);
    }
    auto overlaps = [&](const Vec3& x, double radius) {
        for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const Vec3 probe{x.x + dx * cell, x.y + dy * cell, x.z + dz * cell};
                    const auto found = grid.find(key(probe));
                    if (found == grid.end()) {
                        continue;
                    }
                    for (const std::size_t j : found->second) {
                        const double contact = radius + particles.radius[j];
                        if (norm2(x - particles.position[j]) < contact * contact) {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    };

    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t max_attempts = 1000 * count + 10000;
    std::size_t placed = 0;
    for (std::size_t attempt = 0; placed < count; ++attempt) {
        if (attempt == max_attempts) {
            throw Error(
                fmt::format("insertion: placed only {} of {} spheres after {} attempts; the region "
                            "(height {} m) is too full: make it taller or insert fewer spheres",
                            placed, count, max_attempts, region.z_max - region.z_min));
        }
        const double radius = radii[placed];
        // A small margin keeps new spheres off the cylinder wall (no initial wall overlap).
        const double r_max = (region.cylinder_radius - radius) * (1.0 - 1e-9);
        // Uniform in the disc: r = R sqrt(u).
        const double r = r_max * std::sqrt(unit(rng));
        const double angle = 2.0 * std::numbers::pi * unit(rng);
        const Vec3 x{r * std::cos(angle), r * std::sin(angle),
                     region.z_min + radius +
                         (region.z_max - region.z_min - 2.0 * radius) * unit(rng)};
        if (overlaps(x, radius)) {
            continue;
        }
        const std::size_t index = particles.add(x, radius, materials[placed], temperature);
        grid[key(x)].push_back(index);
        ++placed;
    }
}

} // namespace tdem
