#include "tdem/config/SizeDistribution.hpp"

#include "tdem/core/Material.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace tdem {
namespace {

double standardNormalCdf(double x) noexcept {
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

/// The share of the untruncated distribution inside the bounds.
double acceptance(const SizeDistribution& size) noexcept {
    if (size.kind == SizeDistributionKind::Normal) {
        return standardNormalCdf((size.max_radius - size.mean_radius) / size.radius_std) -
               standardNormalCdf((size.min_radius - size.mean_radius) / size.radius_std);
    }
    const LogNormalParameters p = logNormalParameters(size.mean_radius, size.radius_std);
    return standardNormalCdf((std::log(size.max_radius) - p.mu) / p.sigma) -
           standardNormalCdf((std::log(size.min_radius) - p.mu) / p.sigma);
}

/// E[R] and E[R^3] of the truncated density by Simpson's rule, in the variable the density is a
/// Gaussian of (R for the normal, ln R for the log-normal), over the bounds cut to 12 standard
/// deviations about the centre: a narrow distribution between wide bounds is still resolved.
SizeMoments continuousMoments(const SizeDistribution& size) {
    const bool normal = size.kind == SizeDistributionKind::Normal;
    const LogNormalParameters ln = logNormalParameters(size.mean_radius, size.radius_std);
    const double centre = normal ? size.mean_radius : ln.mu;
    const double spread = normal ? size.radius_std : ln.sigma;
    const auto variable = [&](double r) { return normal ? r : std::log(r); };
    const double lo = std::max(variable(size.min_radius), centre - 12.0 * spread);
    const double hi = std::min(variable(size.max_radius), centre + 12.0 * spread);
    constexpr int intervals = 4096;
    const double h = (hi - lo) / intervals;
    double weight = 0.0;
    double first = 0.0;
    double third = 0.0;
    for (int k = 0; k <= intervals; ++k) {
        const double x = lo + h * k;
        const double z = (x - centre) / spread;
        const double w =
            (k == 0 || k == intervals ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * std::exp(-0.5 * z * z);
        const double r = normal ? x : std::exp(x);
        weight += w;
        first += w * r;
        third += w * r * r * r;
    }
    SizeMoments m;
    m.mean_radius = first / weight;
    m.mean_volume = 4.0 / 3.0 * std::numbers::pi * third / weight;
    m.smallest = size.min_radius;
    m.largest = size.max_radius;
    m.acceptance = acceptance(size);
    return m;
}

} // namespace

LogNormalParameters logNormalParameters(double mean, double std) noexcept {
    const double sigma2 = std::log1p(std * std / (mean * mean));
    return {std::log(mean) - 0.5 * sigma2, std::sqrt(sigma2)};
}

std::vector<double> numberFractions(const SizeDistribution& size) {
    std::vector<double> shares = size.fractions;
    if (size.fractions_by == FractionBasis::Volume) {
        for (std::size_t k = 0; k < shares.size(); ++k) {
            shares[k] /= sphereVolume(size.radii[k]);
        }
    }
    const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
    for (double& s : shares) {
        s /= total;
    }
    return shares;
}

std::vector<std::size_t> splitCount(std::size_t count, const std::vector<double>& shares) {
    std::vector<std::size_t> counts(shares.size());
    std::vector<double> remainder(shares.size());
    std::size_t given = 0;
    for (std::size_t k = 0; k < shares.size(); ++k) {
        const double exact = static_cast<double>(count) * shares[k];
        counts[k] = static_cast<std::size_t>(std::floor(exact));
        remainder[k] = exact - static_cast<double>(counts[k]);
        given += counts[k];
    }
    std::vector<std::size_t> order(shares.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return remainder[x] > remainder[y]; });
    for (std::size_t k = 0; given < count && k < order.size(); ++k, ++given) {
        ++counts[order[k]];
    }
    return counts;
}

SizeMoments sizeMoments(const SizeDistribution& size, double mono_radius) {
    switch (size.kind) {
    case SizeDistributionKind::Mono:
        return {mono_radius, sphereVolume(mono_radius), mono_radius, mono_radius, 1.0};
    case SizeDistributionKind::Discrete: {
        const std::vector<double> shares = numberFractions(size);
        SizeMoments m;
        for (std::size_t k = 0; k < shares.size(); ++k) {
            m.mean_radius += shares[k] * size.radii[k];
            m.mean_volume += shares[k] * sphereVolume(size.radii[k]);
        }
        m.smallest = *std::min_element(size.radii.begin(), size.radii.end());
        m.largest = *std::max_element(size.radii.begin(), size.radii.end());
        return m;
    }
    case SizeDistributionKind::Normal:
    case SizeDistributionKind::LogNormal:
        break;
    }
    return continuousMoments(size);
}

} // namespace tdem
