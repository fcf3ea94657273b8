#include "tdem/analysis/HeightBinning.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

namespace tdem {
namespace {

using std::numbers::pi;

// Volume of a spherical cap of height h (0 <= h <= 2R), the textbook pi h^2 (3R - h) / 3.
double capVolume(double radius, double h) {
    return pi * h * h * (3.0 * radius - h) / 3.0;
}

TEST(HeightBinning, SliceMatchesCapFormula) {
    const double r = 0.002;
    const double zc = 0.05;
    for (const double h : {0.0, 1e-4, 0.0007, 0.002, 0.0031, 0.004}) {
        // Below the plane z = zc - r + h lies a cap of height h; above it the rest.
        const double plane = zc - r + h;
        EXPECT_NEAR(sphereSliceVolume(zc, r, -1.0, plane), capVolume(r, h), 1e-14 * r * r * r);
        EXPECT_NEAR(sphereSliceVolume(zc, r, plane, 1.0), capVolume(r, 2.0 * r - h),
                    1e-14 * r * r * r);
    }
    // A slab between two planes is a difference of caps.
    EXPECT_NEAR(sphereSliceVolume(zc, r, zc - 0.0005, zc + 0.0012),
                capVolume(r, r + 0.0012) - capVolume(r, r - 0.0005), 1e-14 * r * r * r);
    EXPECT_EQ(sphereSliceVolume(zc, r, zc + r, zc + 2.0 * r), 0.0);
}

TEST(HeightBinning, SlicesOfEverySphereSumToItsVolume) {
    // Random spheres inside [0, L] at arbitrary heights, bins narrower and wider than a diameter.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> radius_of(0.001, 0.004);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double length = 0.1;
    std::vector<Vec3> position;
    std::vector<double> radius;
    for (int s = 0; s < 200; ++s) {
        const double r = radius_of(rng);
        radius.push_back(r);
        position.push_back({0.0, 0.0, r + unit(rng) * (length - 2.0 * r)});
    }
    for (const std::size_t count : {1u, 7u, 40u, 333u}) {
        const BinWeights w = binVolumes(position, radius, HeightBins{0.0, length, count});
        ASSERT_EQ(w.sphereCount(), position.size());
        for (std::size_t s = 0; s < position.size(); ++s) {
            double sum = 0.0;
            for (std::uint32_t e = w.offset[s]; e < w.offset[s + 1]; ++e) {
                sum += w.volume[e];
                // Each slice is the independent cap difference for its bin.
                const double lo = std::max(w.bins.lower(w.bin[e]), position[s].z - radius[s]);
                const double hi = std::min(w.bins.upper(w.bin[e]), position[s].z + radius[s]);
                const double expected = capVolume(radius[s], hi - (position[s].z - radius[s])) -
                                        capVolume(radius[s], lo - (position[s].z - radius[s]));
                EXPECT_NEAR(w.volume[e], expected, 1e-12 * sphereVolume(radius[s]));
            }
            // Round-off of a few subtractions of ~R^3 terms: 1e-13 relative is ample.
            EXPECT_NEAR(sum, sphereVolume(radius[s]), 1e-13 * sphereVolume(radius[s]));
        }
    }
}

TEST(HeightBinning, OnlyThePartInsideTheRangeCounts) {
    const double r = 0.002;
    // Centre 0.5 mm above the bottom wall: the cap of height 1.5 mm below z = 0 is cut off; centre
    // 1 mm below the plate at z = 0.01: the cap of height 1 mm above it is cut off.
    const std::vector<Vec3> position{{0, 0, 0.0005}, {0, 0, 0.009}, {0, 0, -0.01}};
    const std::vector<double> radius{r, r, r};
    const BinWeights w = binVolumes(position, radius, HeightBins{0.0, 0.01, 5});
    const std::vector<double> solid = binSolidVolume(w);
    double total = 0.0;
    for (const double v : solid) {
        total += v;
    }
    const double expected = 2.0 * sphereVolume(r) - capVolume(r, 0.0015) - capVolume(r, 0.001);
    EXPECT_NEAR(total, expected, 1e-13 * sphereVolume(r));
    EXPECT_EQ(w.offset[3] - w.offset[2], 0u); // the sphere entirely below the wall is absent
}

TEST(HeightBinning, TemperatureIsVolumeWeightedAndSolidFractionUsesTheCylinder) {
    // Bin 0 = [0, 0.01]: sphere A (R = 2 mm, 400 K) wholly inside, sphere B (R = 3 mm, 300 K)
    // centred on the bin top, so half of it in bin 0 and half in bin 1. Bin 2 is empty.
    const double ra = 0.002;
    const double rb = 0.003;
    const std::vector<Vec3> position{{0, 0, 0.005}, {0.01, 0, 0.01}};
    const std::vector<double> radius{ra, rb};
    const std::vector<double> temperature{400.0, 300.0};
    const BinWeights w = binVolumes(position, radius, HeightBins{0.0, 0.03, 3});
    const std::vector<double> t = binTemperature(w, temperature);
    const double va = sphereVolume(ra);
    const double vb = 0.5 * sphereVolume(rb);
    EXPECT_NEAR(t[0], (400.0 * va + 300.0 * vb) / (va + vb), 1e-12);
    EXPECT_NEAR(t[1], 300.0, 1e-12);
    EXPECT_TRUE(std::isnan(t[2]));

    const double rc = 0.0305;
    const std::vector<double> phi = binSolidFraction(w, rc);
    EXPECT_NEAR(phi[0], (va + vb) / (pi * rc * rc * 0.01), 1e-13);
    EXPECT_NEAR(phi[1], vb / (pi * rc * rc * 0.01), 1e-13);
    EXPECT_EQ(phi[2], 0.0);
}

TEST(HeightBinning, ParticlesOverloadBinsLocalParticles) {
    Particles p;
    p.add({0, 0, 0.004}, 0.002, 0, 350.0);
    p.add({0, 0, 0.012}, 0.002, 0, 450.0);
    const BinWeights w = binVolumes(p, HeightBins{0.0, 0.016, 2});
    const std::vector<double> t = binTemperature(w, p.temperature);
    EXPECT_DOUBLE_EQ(t[0], 350.0);
    EXPECT_DOUBLE_EQ(t[1], 450.0);
}

TEST(HeightBinning, RejectsBadInput) {
    const std::vector<Vec3> position{{0, 0, 0}};
    const std::vector<double> radius{0.001, 0.002};
    EXPECT_THROW(binVolumes(position, radius, HeightBins{0.0, 1.0, 2}), Error);
    EXPECT_THROW(binVolumes(position, std::span(radius).first(1), HeightBins{1.0, 1.0, 2}), Error);
    EXPECT_THROW(binVolumes(position, std::span(radius).first(1), HeightBins{0.0, 1.0, 0}), Error);
    const std::vector<Vec3> nan_height{{0, 0, std::nan("")}};
    EXPECT_THROW(binVolumes(nan_height, std::span(radius).first(1), HeightBins{0.0, 1.0, 2}),
                 Error);
    const std::vector<double> zero_radius{0.0};
    EXPECT_THROW(binVolumes(position, zero_radius, HeightBins{0.0, 1.0, 2}), Error);
}

} // namespace
} // namespace tdem
