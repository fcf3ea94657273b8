#include "tdem/analysis/ContactStatistics.hpp"

#include "tdem/core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

namespace tdem {
namespace {

using std::numbers::pi;
constexpr double sphere_radius = 0.002;

/// A block of `cells`^3 unit cells of a cubic lattice (basis in units of the cell edge), z axis
/// along [001], centred on the origin, spheres of `sphere_radius` squeezed by 0.1 % so nearest
/// neighbours overlap. Contacts by brute force over all pairs, normal from j to i.
struct AngleLattice {
    Particles particles;
    PairContacts pairs;

    AngleLattice(const std::vector<Vec3>& basis, double nearest_in_cells, int cells) {
        const double edge = 2.0 * sphere_radius * 0.999 / nearest_in_cells;
        const double shift = 0.5 * cells * edge;
        for (int a = 0; a < cells; ++a) {
            for (int b = 0; b < cells; ++b) {
                for (int c = 0; c < cells; ++c) {
                    for (const Vec3& site : basis) {
                        const Vec3 p = (Vec3{double(a), double(b), double(c)} + site) * edge;
                        particles.add(p - Vec3{shift, shift, shift}, sphere_radius);
                    }
                }
            }
        }
        for (std::uint32_t i = 0; i < particles.size(); ++i) {
            for (std::uint32_t j = i + 1; j < particles.size(); ++j) {
                const Vec3 d = particles.position[i] - particles.position[j];
                const double distance = norm(d);
                if (distance < 2.0 * sphere_radius) {
                    pairs.push(i, j, 2.0 * sphere_radius - distance, d / distance);
                }
            }
        }
        half_size = shift;
    }
    double half_size = 0.0;

    /// The interior: centres more than one nearest-neighbour distance (plus slack) from the
    /// block's faces, as a cylinder region inscribed in the block.
    BulkRegion interior() const {
        return BulkRegion{-half_size, half_size, 0.0, 0.0, half_size, 2.5 * sphere_radius};
    }
};

const std::vector<Vec3> simple_cubic{{0, 0, 0}};
const std::vector<Vec3> fcc{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
const std::vector<Vec3> bcc{{0, 0, 0}, {0.5, 0.5, 0.5}};

/// Sum over bins of pdf * width, and the share in the bin holding `angle`.
double shareAt(const AngleHistogram& h, double angle) {
    const auto k = std::min(static_cast<std::size_t>(angle / h.bin_width), h.pdf.size() - 1);
    return h.pdf[k] * h.bin_width;
}

TEST(ContactStatistics, ContactAngleIsFoldedPolarAngle) {
    EXPECT_DOUBLE_EQ(contactAngle({0, 0, 1}), 0.0);
    EXPECT_DOUBLE_EQ(contactAngle({0, 0, -1}), 0.0);
    EXPECT_DOUBLE_EQ(contactAngle({1, 0, 0}), pi / 2);
    EXPECT_NEAR(contactAngle({1, 0, -1}), pi / 4, 1e-15);
    EXPECT_NEAR(contactAngle({0.0, 3.0 * std::sqrt(3.0), 3.0}), pi / 3, 1e-15); // not unit
}

TEST(ContactStatistics, SimpleCubicHasPeaksAtZeroAndRightAngle) {
    // n^3 block: n^2 (n - 1) contacts along each axis, so 1/3 vertical (phi = 0) and 2/3
    // horizontal (phi = pi/2), nothing else.
    const AngleLattice lattice(simple_cubic, 1.0, 6);
    ASSERT_EQ(lattice.pairs.size(), 3u * 36u * 5u);
    const AngleHistogram h = contactAnglePdf(lattice.pairs, 18);
    EXPECT_EQ(h.samples, lattice.pairs.size());
    EXPECT_NEAR(shareAt(h, 0.0), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(shareAt(h, pi / 2), 2.0 / 3.0, 1e-15);
    EXPECT_NEAR(h.pdf[0], 1.0 / 3.0 / (pi / 36.0), 1e-12);
    for (std::size_t k = 1; k + 1 < h.pdf.size(); ++k) {
        EXPECT_EQ(h.pdf[k], 0.0);
    }
    EXPECT_NEAR(meanCoordination(lattice.particles, lattice.pairs, lattice.interior()), 6.0, 1e-15);
    EXPECT_DOUBLE_EQ(meanCoordination(lattice.particles.size(), lattice.pairs),
                     2.0 * 3.0 * 36.0 * 5.0 / 216.0);
}

TEST(ContactStatistics, FaceCentredCubicHasPeaksAtQuarterAndRightAngle) {
    // FCC neighbours (+-1, +-1, 0)/sqrt2 and permutations: with z along [001], 4 of 12 are
    // horizontal (pi/2) and 8 at 45 degrees (n_z = 1/sqrt 2).
    const AngleLattice lattice(fcc, std::sqrt(0.5), 4);
    // 15 bins put pi/4 mid-bin (with 18 it is a bin edge, and round-off picks the side).
    const AngleHistogram h = contactAnglePdf(lattice.pairs, 15);
    EXPECT_NEAR(shareAt(h, pi / 4) + shareAt(h, pi / 2), 1.0, 1e-14);
    EXPECT_GT(shareAt(h, pi / 4), 0.6);
    EXPECT_NEAR(meanCoordination(lattice.particles, lattice.pairs, lattice.interior()), 12.0,
                1e-15);
    // Each interior particle has the bulk's 12 neighbours, 8 at 45 degrees and 4 horizontal:
    // its contacts, each counted once per interior end, split exactly 2/3 : 1/3.
    std::vector<Vec3> seen_from_interior;
    const BulkRegion region = lattice.interior();
    for (std::size_t c = 0; c < lattice.pairs.size(); ++c) {
        for (const std::uint32_t end : {lattice.pairs.i[c], lattice.pairs.j[c]}) {
            if (region.contains(lattice.particles.position[end])) {
                seen_from_interior.push_back(lattice.pairs.normal[c]);
            }
        }
    }
    ASSERT_GT(seen_from_interior.size(), 12u);
    const AngleHistogram bulk = contactAnglePdf(seen_from_interior, 15);
    EXPECT_NEAR(shareAt(bulk, pi / 4), 2.0 / 3.0, 1e-14);
    EXPECT_NEAR(shareAt(bulk, pi / 2), 1.0 / 3.0, 1e-14);
}

TEST(ContactStatistics, BodyCentredCubicHasOnePeakAtTheCubeDiagonal) {
    // BCC neighbours (+-1, +-1, +-1)/sqrt3: all at arccos(1/sqrt 3) = 0.9553 rad from e_z.
    const AngleLattice lattice(bcc, std::sqrt(3.0) / 2.0, 5);
    const AngleHistogram h = contactAnglePdf(lattice.pairs, 90);
    const double angle = std::acos(1.0 / std::sqrt(3.0));
    EXPECT_NEAR(shareAt(h, angle), 1.0, 1e-14);
    EXPECT_NEAR(meanCoordination(lattice.particles, lattice.pairs, lattice.interior()), 8.0, 1e-15);
}

TEST(ContactStatistics, IsotropicNormalsGiveSineDistribution) {
    // Uniform directions on the sphere: P(phi_c in bin) = cos(lo) - cos(hi). 2e5 samples; each
    // bin's count is binomial, so 5 standard deviations bound it (a false alarm ~1e-6 per bin).
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> gauss;
    std::vector<Vec3> normals;
    const std::size_t n = 200000;
    for (std::size_t s = 0; s < n; ++s) {
        normals.push_back({gauss(rng), gauss(rng), gauss(rng)});
    }
    const AngleHistogram h = contactAnglePdf(normals, 18);
    double area = 0.0;
    for (std::size_t k = 0; k < h.pdf.size(); ++k) {
        const double lo = static_cast<double>(k) * h.bin_width;
        const double hi = lo + h.bin_width;
        const double p = std::cos(lo) - std::cos(hi);
        const double sigma = std::sqrt(p * (1.0 - p) / static_cast<double>(n));
        EXPECT_NEAR(h.pdf[k] * h.bin_width, p, 5.0 * sigma) << "bin " << k;
        EXPECT_NEAR(h.centre[k], 0.5 * (lo + hi), 1e-15);
        area += h.pdf[k] * h.bin_width;
    }
    EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(ContactStatistics, EmptyAndBadInput) {
    const AngleHistogram h = contactAnglePdf(PairContacts{}, 10);
    EXPECT_EQ(h.samples, 0u);
    EXPECT_EQ(h.pdf[3], 0.0);
    EXPECT_THROW(contactAnglePdf(PairContacts{}, 0), Error);
    const std::vector<Vec3> zero{{0, 0, 0}};
    EXPECT_THROW(contactAnglePdf(zero, 4), Error);
    EXPECT_EQ(meanCoordination(0, PairContacts{}), 0.0);
}

} // namespace
} // namespace tdem
