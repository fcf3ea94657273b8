// The sizes and materials of a random bed: the moments of the truncated distributions against
// their closed forms, exact counts of discrete shares and mixtures, draws that follow the
// distribution, and a polydisperse insertion without overlaps.
#include "tdem/workflow/BedComposition.hpp"

#include "tdem/io/CaseFile.hpp"
#include "tdem/workflow/Insertion.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <numeric>

namespace tdem {
namespace {

double compositionCdf(double x) {
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

TEST(BedComposition, LogNormalMomentsMatchTheClosedForm) {
    // E[R^k | a < R < b] = exp(k mu + k^2 s^2 / 2) [Phi((ln b - mu - k s^2) / s) - Phi((ln a - mu
    // - k s^2) / s)] / [Phi((ln b - mu) / s) - Phi((ln a - mu) / s)].
    SizeDistribution d;
    d.kind = SizeDistributionKind::LogNormal;
    d.mean_radius = 0.002;
    d.radius_std = 0.0006;
    d.min_radius = 0.0012;
    d.max_radius = 0.0035;
    const LogNormalParameters p = logNormalParameters(d.mean_radius, d.radius_std);
    const auto moment = [&](double k) {
        const double s2 = p.sigma * p.sigma;
        const double la = std::log(d.min_radius);
        const double lb = std::log(d.max_radius);
        return std::exp(k * p.mu + 0.5 * k * k * s2) *
               (compositionCdf((lb - p.mu - k * s2) / p.sigma) -
                compositionCdf((la - p.mu - k * s2) / p.sigma)) /
               (compositionCdf((lb - p.mu) / p.sigma) - compositionCdf((la - p.mu) / p.sigma));
    };
    const SizeMoments m = sizeMoments(d, 0.0);
    EXPECT_NEAR(m.mean_radius, moment(1.0), 1e-10 * moment(1.0));
    EXPECT_NEAR(m.mean_volume, 4.0 / 3.0 * std::numbers::pi * moment(3.0), 1e-10 * m.mean_volume);
    // Untruncated, the parameters give back the mean and the standard deviation.
    EXPECT_NEAR(std::exp(p.mu + 0.5 * p.sigma * p.sigma), d.mean_radius, 1e-15);
}

TEST(BedComposition, TruncatedNormalMeanMatchesTheClosedForm) {
    // E[R] = m + s (phi(alpha) - phi(beta)) / (Phi(beta) - Phi(alpha)).
    SizeDistribution d;
    d.kind = SizeDistributionKind::Normal;
    d.mean_radius = 0.002;
    d.radius_std = 0.0005;
    d.min_radius = 0.0016;
    d.max_radius = 0.0032;
    const double alpha = (d.min_radius - d.mean_radius) / d.radius_std;
    const double beta = (d.max_radius - d.mean_radius) / d.radius_std;
    const auto pdf = [](double x) {
        return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi);
    };
    const double kept = compositionCdf(beta) - compositionCdf(alpha);
    const double mean = d.mean_radius + d.radius_std * (pdf(alpha) - pdf(beta)) / kept;
    const SizeMoments m = sizeMoments(d, 0.0);
    EXPECT_NEAR(m.mean_radius, mean, 1e-12 * mean);
    EXPECT_NEAR(m.acceptance, kept, 1e-15);
    EXPECT_EQ(m.smallest, d.min_radius);
    EXPECT_EQ(m.largest, d.max_radius);
}

TEST(BedComposition, NarrowDistributionBetweenWideBoundsIsResolved) {
    // A standard deviation far below the bounds' span: the integration keeps to 12 of them.
    for (const SizeDistributionKind kind :
         {SizeDistributionKind::Normal, SizeDistributionKind::LogNormal}) {
        SizeDistribution d;
        d.kind = kind;
        d.mean_radius = 0.002;
        d.radius_std = 1e-8;
        d.min_radius = 0.0001;
        d.max_radius = 0.01;
        const SizeMoments m = sizeMoments(d, 0.0);
        EXPECT_NEAR(m.mean_radius, 0.002, 1e-12);
        EXPECT_NEAR(m.mean_volume, 4.0 / 3.0 * std::numbers::pi * 8e-9, 1e-8 * m.mean_volume);
        EXPECT_NEAR(m.acceptance, 1.0, 1e-15);
    }
}

TEST(BedComposition, SplitCountGivesWholeNumbersByTheLargestRemainder) {
    EXPECT_EQ(splitCount(10, {0.25, 0.25, 0.5}), (std::vector<std::size_t>{3, 2, 5}));
    EXPECT_EQ(splitCount(7, {1.0 / 3, 1.0 / 3, 1.0 / 3}), (std::vector<std::size_t>{3, 2, 2}));
    const std::vector<std::size_t> counts = splitCount(1001, {0.1, 0.2, 0.3, 0.4});
    EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), std::size_t{0}), 1001u);
}

TEST(BedComposition, VolumeSharesGiveTheirCountsToOneSphere) {
    const CaseConfig c = parseCaseString("[particles]\ncount = 1000\nsize_distribution = "
                                         "\"discrete\"\nradii = [0.001, 0.002]\n"
                                         "radius_fractions = [0.3, 0.7]\n");
    const BedComposition bed = drawBedComposition(c.particles, sphereMaterialNames(c));
    ASSERT_EQ(bed.radii.size(), 1000u);
    EXPECT_TRUE(std::is_sorted(bed.radii.rbegin(), bed.radii.rend()));
    // By number 0.3 / 1 : 0.7 / 8, i.e. 774.2 small and 225.8 large spheres.
    const auto small = std::count(bed.radii.begin(), bed.radii.end(), 0.001);
    EXPECT_EQ(small, 774);
    const double small_volume = static_cast<double>(small);
    const double large_volume = 8.0 * static_cast<double>(1000 - small);
    EXPECT_NEAR(small_volume / (small_volume + large_volume), 0.3, 8.0 / 2582.0);
    EXPECT_NEAR(particleSizes(c.particles).mean_radius,
                0.001 * (0.3 / 0.3875) + 0.002 * (0.0875 / 0.3875), 1e-15);
}

TEST(BedComposition, NormalDrawsFollowTheTruncatedDistribution) {
    const char* text = "[particles]\ncount = 20000\nsize_distribution = \"normal\"\n"
                       "mean_radius = 0.002\nradius_std = 0.0004\nmin_radius = 0.0014\n"
                       "max_radius = 0.0030\nseed = 5\n[container]\nheight = 2.0\n";
    const CaseConfig c = parseCaseString(text);
    const BedComposition bed = drawBedComposition(c.particles, sphereMaterialNames(c));
    EXPECT_GE(*std::min_element(bed.radii.begin(), bed.radii.end()), 0.0014);
    EXPECT_LE(*std::max_element(bed.radii.begin(), bed.radii.end()), 0.0030);
    const double mean = std::accumulate(bed.radii.begin(), bed.radii.end(), 0.0) / 20000.0;
    // The truncated standard deviation is below 0.0004: four standard errors of the mean.
    EXPECT_NEAR(mean, particleSizes(c.particles).mean_radius, 4.0 * 0.0004 / std::sqrt(20000.0));
    EXPECT_EQ(drawBedComposition(c.particles, sphereMaterialNames(c)).radii, bed.radii);
    CaseConfig other = c;
    other.particles.seed = 6;
    EXPECT_NE(drawBedComposition(other.particles, sphereMaterialNames(c)).radii, bed.radii);
}

TEST(BedComposition, MaterialsAreDealtInTheirSharesIndependentlyOfSize) {
    const CaseConfig c = parseCaseString(
        "[materials.steel]\ndensity = 7800.0\n[particles]\ncount = 4000\n"
        "size_distribution = \"discrete\"\nradii = [0.001, 0.002]\nradius_fractions = [0.5, 0.5]\n"
        "fractions_by = \"number\"\nmaterials = [\"default\", \"steel\"]\n"
        "material_fractions = [0.75, 0.25]\n");
    const BedComposition bed = drawBedComposition(c.particles, sphereMaterialNames(c));
    EXPECT_EQ(std::count(bed.materials.begin(), bed.materials.end(), 1), 1000);
    // Among the 2000 large spheres (first: largest first) steel is a binomial share of 1/4.
    const auto large_steel = std::count(bed.materials.begin(), bed.materials.begin() + 2000, 1);
    EXPECT_NEAR(static_cast<double>(large_steel), 500.0, 4.0 * std::sqrt(2000 * 0.25 * 0.75));
}

TEST(BedComposition, PolydisperseInsertionPlacesEverySphereApartInsideTheCylinder) {
    const CaseConfig c = parseCaseString(
        "[particles]\ncount = 300\nsize_distribution = \"lognormal\"\nmean_radius = 0.001\n"
        "radius_std = 0.0003\nmin_radius = 0.0005\nmax_radius = 0.002\n[container]\n"
        "radius = 0.01\n");
    const BedComposition composition = drawBedComposition(c.particles, sphereMaterialNames(c));
    const double height = insertionHeight(c.particles, c.container.radius);
    Particles p;
    insertRandomSpheres(p, composition.radii, composition.materials,
                        {c.container.radius, 0.0, height}, 1);
    ASSERT_EQ(p.size(), 300u);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        EXPECT_LT(std::hypot(x.x, x.y) + p.radius[i], c.container.radius);
        EXPECT_GE(x.z - p.radius[i], 0.0);
        EXPECT_LE(x.z + p.radius[i], height);
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            EXPECT_GE(norm(x - p.position[j]), p.radius[i] + p.radius[j]);
        }
    }
}

} // namespace
} // namespace tdem
