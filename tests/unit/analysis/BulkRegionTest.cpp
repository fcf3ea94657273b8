#include "tdem/analysis/BulkRegion.hpp"

#include "tdem/analysis/HeightBinning.hpp"
#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace tdem {
namespace {

using std::numbers::pi;

/// Independent volume of a sphere (radius R, axis distance d) inside an infinitely tall cylinder
/// of radius rho: integrate over the distance s from the sphere's vertical axis, V = int_0^R
/// 2 sqrt(R^2 - s^2) * (arc of the circle of radius s inside the cylinder) ds, with s = R sin u
/// and a 400000-point midpoint rule. The arc has sqrt kinks, so its error falls like h^1.5:
/// measured against the code 3.7e-10 of the sphere volume at this n and 1.1e-11 at 10 n.
double volumeByShells(double radius, double d, double rho) {
    const int n = 400000;
    const double h = 0.5 * pi / n;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
        const double u = (k + 0.5) * h;
        const double s = radius * std::sin(u);
        double half_angle = 0.0;
        if (s + d <= rho) {
            half_angle = pi;
        } else if (s < d + rho && d < s + rho) {
            half_angle =
                std::acos(std::clamp((s * s + d * d - rho * rho) / (2.0 * s * d), -1.0, 1.0));
        }
        // 2 sqrt(R^2 - s^2) * 2 s half_angle * ds, ds = R cos u du, sqrt(R^2 - s^2) = R cos u.
        sum += 4.0 * radius * radius * radius * std::cos(u) * std::cos(u) * std::sin(u) *
               half_angle * h;
    }
    return sum;
}

TEST(BulkRegion, SphereCutByTheCylinderMatchesShellIntegral) {
    const double r = 0.002;
    const BulkRegion region{0.0, 1.0, 0.01, -0.02, 0.0305, 0.004}; // inner radius 0.0265
    const double rho = region.radius - region.margin;
    for (const double d : {0.0, rho - r, rho - 0.5 * r, rho - 1e-9, rho, rho + 0.7 * r, rho + r}) {
        const Vec3 centre{region.axis_x + d * std::cos(0.3), region.axis_y + d * std::sin(0.3),
                          0.5};
        const double expected = volumeByShells(r, d, rho);
        // 5e-9 of the sphere volume: ten times the shell integral's own measured error.
        EXPECT_NEAR(sphereVolumeInside(region, centre, r), expected, 5e-9 * sphereVolume(r))
            << "d - rho = " << d - rho;
    }
    // Tiny cylinder inside the sphere: the cylinder's piece of length 2 sqrt(R^2 - ...) is nearly
    // a full cylinder section; the shell integral covers this case too.
    const BulkRegion thin{0.0, 1.0, 0.0, 0.0, 0.0006, 0.0};
    EXPECT_NEAR(sphereVolumeInside(thin, {0.0002, 0.0, 0.5}, r), volumeByShells(r, 0.0002, 0.0006),
                5e-9 * sphereVolume(r));
}

TEST(BulkRegion, HeightClippingIsAdditive) {
    // A sphere straddling the side wall split by a plane into two bulk regions: the parts add up,
    // and with the wall far away each part is the slab formula.
    const double r = 0.002;
    const Vec3 centre{0.0265, 0.0, 0.0101};
    const BulkRegion below{0.0, 0.0103, 0.0, 0.0, 0.0265, 0.0};
    const BulkRegion above{0.0103, 1.0, 0.0, 0.0, 0.0265, 0.0};
    const BulkRegion whole{0.0, 1.0, 0.0, 0.0, 0.0265, 0.0};
    EXPECT_NEAR(sphereVolumeInside(below, centre, r) + sphereVolumeInside(above, centre, r),
                sphereVolumeInside(whole, centre, r), 1e-10 * sphereVolume(r));
    const BulkRegion wide{0.0, 0.0103, 0.0, 0.0, 1.0, 0.0};
    EXPECT_DOUBLE_EQ(sphereVolumeInside(wide, centre, r),
                     sphereSliceVolume(0.0101, r, 0.0, 0.0103));
}

TEST(BulkRegion, SolidFractionOfAKnownArrangement) {
    // Bulk: radius 0.02 - 0.004, height 0.1 - 2 * 0.004. One sphere wholly inside, one centred
    // on the bulk's top face (half in), one outside: phi = 1.5 V / V_bulk.
    const double r = 0.002;
    const BulkRegion region{0.0, 0.1, 0.0, 0.0, 0.02, 0.004};
    Particles p;
    p.add({0.0, 0.0, 0.05}, r);
    p.add({0.005, 0.0, 0.096}, r);
    p.add({0.019, 0.0, 0.05}, r);
    const double bulk = pi * 0.016 * 0.016 * 0.092;
    EXPECT_DOUBLE_EQ(region.volume(), bulk);
    EXPECT_NEAR(bulkSolidFraction(p, region), 1.5 * sphereVolume(r) / bulk, 1e-14);
    EXPECT_TRUE(region.contains({0.0, 0.0, 0.05}));
    EXPECT_FALSE(region.contains({0.017, 0.0, 0.05}));
    EXPECT_FALSE(region.contains({0.0, 0.0, 0.097}));
    EXPECT_THROW(bulkSolidFraction(p, BulkRegion{0.0, 0.1, 0.0, 0.0, 0.02, 0.03}), Error);
}

} // namespace
} // namespace tdem
