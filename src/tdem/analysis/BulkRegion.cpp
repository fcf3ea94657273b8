#include "tdem/analysis/BulkRegion.hpp"

#include "tdem/analysis/HeightBinning.hpp"
#include "tdem/core/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace tdem {
namespace {

using std::numbers::pi;
constexpr int gauss_points = 20;

struct GaussLegendre {
    std::array<double, gauss_points> node{};
    std::array<double, gauss_points> weight{};
};

/// Nodes and weights on [-1, 1], by Newton's method on P_n from Chebyshev-like starts.
GaussLegendre makeGaussLegendre() {
    GaussLegendre rule;
    const int n = gauss_points;
    for (int k = 0; k < n; ++k) {
        double x = std::cos(pi * (k + 0.75) / (n + 0.5));
        double derivative = 1.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1.0;
            double p1 = x;
            for (int order = 2; order <= n; ++order) {
                const double p2 = ((2.0 * order - 1.0) * x * p1 - (order - 1.0) * p0) / order;
                p0 = p1;
                p1 = p2;
            }
            derivative = n * (x * p1 - p0) / (x * x - 1.0);
            const double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-16) {
                break;
            }
        }
        rule.node[k] = x;
        rule.weight[k] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
    return rule;
}

/// Area of the intersection of two discs of radii r1, r2 whose centres are d apart.
double lensArea(double r1, double r2, double d) noexcept {
    if (d >= r1 + r2) {
        return 0.0;
    }
    if (d <= std::abs(r1 - r2)) {
        const double r = std::min(r1, r2);
        return pi * r * r;
    }
    const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
    const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
    const double kite = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
    return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(kite, 0.0));
}

} // namespace

bool BulkRegion::contains(const Vec3& centre) const noexcept {
    const double dx = centre.x - axis_x;
    const double dy = centre.y - axis_y;
    const double inner = radius - margin;
    return centre.z >= z_bottom + margin && centre.z <= z_top - margin && inner >= 0.0 &&
           dx * dx + dy * dy <= inner * inner;
}

double BulkRegion::volume() const noexcept {
    const double inner = radius - margin;
    const double height = z_top - z_bottom - 2.0 * margin;
    return inner > 0.0 && height > 0.0 ? pi * inner * inner * height : 0.0;
}

double sphereVolumeInside(const BulkRegion& region, const Vec3& centre, double radius) noexcept {
    const double inner = region.radius - region.margin;
    const double z_low = std::max(region.z_bottom + region.margin, centre.z - radius);
    const double z_high = std::min(region.z_top - region.margin, centre.z + radius);
    if (!(inner > 0.0) || !(z_high > z_low)) {
        return 0.0;
    }
    const double d = std::hypot(centre.x - region.axis_x, centre.y - region.axis_y);
    if (d + radius <= inner) {
        return sphereSliceVolume(centre.z, radius, z_low, z_high);
    }
    if (d - radius >= inner) {
        return 0.0;
    }
    // The lens changes form where the sphere's disc radius sqrt(R^2 - u^2) equals |d - inner| or
    // d + inner; between those heights the integrand is smooth.
    // Unused slots hold z_high and become empty pieces.
    std::array<double, 6> cuts{};
    cuts.fill(z_high);
    cuts[0] = z_low;
    std::size_t count = 1;
    for (const double q : {std::abs(d - inner), d + inner}) {
        if (q < radius) {
            const double u = std::sqrt(radius * radius - q * q);
            for (const double z : {centre.z - u, centre.z + u}) {
                if (z > z_low && z < z_high) {
                    cuts[count++] = z;
                }
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());

    static const GaussLegendre rule = makeGaussLegendre();
    double volume = 0.0;
    for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
        const double a = cuts[piece];
        const double length = cuts[piece + 1] - a;
        if (!(length > 0.0)) {
            continue;
        }
        // z = a + length (3 s^2 - 2 s^3), s in [0, 1]: dz vanishes at both ends, which turns the
        // lens's (z - z_k)^(3/2) onset into a smooth s^4.
        for (int k = 0; k < gauss_points; ++k) {
            const double s = 0.5 * (rule.node[k] + 1.0);
            const double z = a + length * s * s * (3.0 - 2.0 * s);
            const double jacobian = 6.0 * length * s * (1.0 - s);
            const double u = z - centre.z;
            const double disc = std::sqrt(std::max(radius * radius - u * u, 0.0));
            volume += 0.5 * rule.weight[k] * jacobian * lensArea(disc, inner, d);
        }
    }
    return volume;
}

double bulkSolidFraction(const Particles& particles, const BulkRegion& region) {
    const double bulk = region.volume();
    if (!(bulk > 0.0)) {
        throw Error("bulkSolidFraction: the bulk region is empty (margin " +
                    std::to_string(region.margin) + " m leaves no volume)");
    }
    double solid = 0.0;
    for (std::size_t p = 0; p < particles.localCount(); ++p) {
        solid += sphereVolumeInside(region, particles.position[p], particles.radius[p]);
    }
    return solid / bulk;
}

} // namespace tdem
