#include "tdem/workflow/BedComposition.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <functional>
#include <random>

namespace tdem {
namespace {

// The sizes and the materials each draw from their own stream, apart from the positions' (the
// seed itself): adding a mixture moves no sphere of a case that had none.
constexpr std::uint64_t kSizeStream = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kMaterialStream = 0xC2B2AE3D27D4EB4FULL;

template <class Distribution>
void drawTruncated(std::vector<double>& radii, Distribution distribution, std::uint64_t seed,
                   double lo, double hi) {
    std::mt19937_64 rng(seed ^ kSizeStream);
    for (double& r : radii) {
        do {
            r = distribution(rng);
        } while (!(r >= lo && r <= hi));
    }
}

std::vector<double> drawRadii(const ParticlesConfig& p) {
    const SizeDistribution& d = p.size;
    std::vector<double> radii(p.count, p.radius);
    switch (d.kind) {
    case SizeDistributionKind::Mono:
        return radii;
    case SizeDistributionKind::Discrete: {
        const std::vector<std::size_t> counts = splitCount(p.count, numberFractions(d));
        radii.clear();
        for (std::size_t k = 0; k < counts.size(); ++k) {
            radii.insert(radii.end(), counts[k], d.radii[k]);
        }
        break;
    }
    case SizeDistributionKind::Normal:
        drawTruncated(radii, std::normal_distribution<double>(d.mean_radius, d.radius_std), p.seed,
                      d.min_radius, d.max_radius);
        break;
    case SizeDistributionKind::LogNormal: {
        const LogNormalParameters ln = logNormalParameters(d.mean_radius, d.radius_std);
        drawTruncated(radii, std::lognormal_distribution<double>(ln.mu, ln.sigma), p.seed,
                      d.min_radius, d.max_radius);
        break;
    }
    }
    std::sort(radii.begin(), radii.end(), std::greater<>());
    return radii;
}

std::vector<std::uint16_t> drawMaterials(const ParticlesConfig& p,
                                         std::span<const std::string> names) {
    std::vector<std::uint16_t> materials(p.count, 0);
    const MaterialMixture& mix = p.mixture;
    if (mix.names.empty()) {
        return materials;
    }
    materials.clear();
    const std::vector<std::size_t> counts = splitCount(p.count, mix.fractions);
    for (std::size_t k = 0; k < counts.size(); ++k) {
        const auto found = std::find(names.begin(), names.end(), mix.names[k]);
        if (found == names.end()) {
            throw Error(
                fmt::format("particles.materials: no material \"{}\" in this case", mix.names[k]));
        }
        materials.insert(materials.end(), counts[k],
                         static_cast<std::uint16_t>(found - names.begin()));
    }
    std::mt19937_64 rng(p.seed ^ kMaterialStream);
    std::shuffle(materials.begin(), materials.end(), rng);
    return materials;
}

} // namespace

BedComposition drawBedComposition(const ParticlesConfig& particles,
                                  std::span<const std::string> material_names) {
    return {drawRadii(particles), drawMaterials(particles, material_names)};
}

} // namespace tdem
