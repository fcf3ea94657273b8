#include "tdem/workflow/DenseBed.hpp"

#include "../io/TestFiles.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Benchmark.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

namespace tdem {
namespace {

// A small soft bed (no stiffening stages): 60 spheres in a column 5 radii wide settle in well
// under a second.
DenseBedSpec smallSpec() {
    DenseBedSpec spec;
    spec.count = 60;
    spec.container_radius = 0.01;
    spec.youngs_modulus = 5.0e6;
    return spec;
}

std::size_t touchingPairs(const Particles& p) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const Vec3 d = p.position[i] - p.position[j];
            const double reach = p.radius[i] + p.radius[j];
            count += d.x * d.x + d.y * d.y + d.z * d.z < reach * reach ? 1 : 0;
        }
    }
    return count;
}

TEST(DenseBed, MadeBedIsAtRestAndItsStatisticsMatchABruteForceCount) {
    const DenseBedSpec spec = smallSpec();
    const DenseBed bed = makeDenseBed(spec);
    const Particles& p = bed.particles;
    ASSERT_EQ(p.size(), spec.count);
    double height = 0.0;
    std::size_t wall_contacts = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p.velocity[i].x, 0.0);
        EXPECT_EQ(p.angular_velocity[i].z, 0.0);
        height = std::max(height, p.position[i].z + p.radius[i]);
        const double r_axis = std::hypot(p.position[i].x, p.position[i].y);
        wall_contacts += (p.position[i].z < p.radius[i] ? 1 : 0) +
                         (r_axis > spec.container_radius - p.radius[i] ? 1 : 0);
    }
    const auto n = static_cast<double>(p.size());
    // Exact: the same contacts counted two ways.
    EXPECT_DOUBLE_EQ(bed.stats.contacts_per_particle,
                     2.0 * static_cast<double>(touchingPairs(p)) / n);
    EXPECT_DOUBLE_EQ(bed.stats.wall_contacts_per_particle, static_cast<double>(wall_contacts) / n);
    EXPECT_DOUBLE_EQ(bed.stats.height, height);
    EXPECT_EQ(bed.stats.kinetic_energy, 0.0);
    // A settled bed: every sphere carried by something (at least ~3 contacts on average).
    EXPECT_GT(bed.stats.contacts_per_particle + bed.stats.wall_contacts_per_particle, 3.0);

    // Solid fraction by Monte Carlo over the bulk (2R margins): 40000 points give a standard
    // error of sqrt(0.6 * 0.4 / 40000) ~ 0.0025; 5 sigma.
    const double margin = 2.0 * spec.radius;
    const double inner = spec.container_radius - margin;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> across(-inner, inner);
    std::uniform_real_distribution<double> up(margin, height - margin);
    std::size_t inside = 0;
    std::size_t total = 0;
    while (total < 40000) {
        const Vec3 x{across(rng), across(rng), up(rng)};
        if (x.x * x.x + x.y * x.y >= inner * inner) {
            continue;
        }
        ++total;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 d = x - p.position[i];
            if (d.x * d.x + d.y * d.y + d.z * d.z < p.radius[i] * p.radius[i]) {
                ++inside;
                break;
            }
        }
    }
    EXPECT_NEAR(bed.stats.solid_fraction, static_cast<double>(inside) / 40000.0, 0.0125);
}

TEST(DenseBed, ATallNarrowColumnComesOutAtRestNotLockedByWallFriction) {
    // 300 spheres in a tube 2.5 radii wide: a 116 R column, where the side wall carries the
    // weight. Stiffened with wall friction, the soft bed's overlaps stay locked in and the
    // energy stored in the contacts grows with the modulus: 1.8e-4 J per sphere (108 m g R), and
    // the bed springs apart (measured by making it so); stiffened against frictionless walls it
    // relaxes to Hertz overlaps under the weight: 7.6e-8 J (0.05 m g R).
    DenseBedSpec spec;
    spec.count = 300;
    spec.container_radius = 0.005;
    spec.youngs_modulus = 5.0e8;
    const DenseBed bed = makeDenseBed(spec);
    ASSERT_GT(bed.stats.height, 100.0 * spec.radius);
    Particles p = bed.particles;
    Walls walls = bed.walls;
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(bed.materials.front(), spec.radius);
    DemSolver solver(p, walls, bed.materials, settings);
    const double weight_energy = p.massOf(0) * 9.81 * spec.radius; // m g R
    EXPECT_LT(solver.elasticEnergy() / static_cast<double>(p.size()), weight_energy);
    // And it stays at rest: after 2000 steps the spheres move at well under 1 mm/s (the locked
    // bed: 6 mm/s).
    solver.run(2000);
    EXPECT_LT(p.kineticEnergy() / static_cast<double>(p.size()), 0.5 * p.massOf(0) * 1e-6);
    EXPECT_GT(bed.stats.contacts_per_particle, 3.0);
}

TEST(DenseBed, CacheReadsBackTheSameBedAndRemakesForAnotherSpec) {
    test::TempDir dir("dense-bed");
    const DenseBedSpec spec = smallSpec();
    const auto path = dir / "bed.csv";
    const DenseBed made = loadOrMakeDenseBed(spec, path);
    int logged = 0;
    const DenseBed read = loadOrMakeDenseBed(spec, path, [&](const std::string&) { ++logged; });
    EXPECT_EQ(logged, 0); // read, not made
    ASSERT_EQ(read.particles.size(), made.particles.size());
    for (std::size_t i = 0; i < made.particles.size(); ++i) {
        EXPECT_EQ(read.particles.position[i].x, made.particles.position[i].x);
        EXPECT_EQ(read.particles.position[i].z, made.particles.position[i].z);
        EXPECT_EQ(read.particles.massOf(i), made.particles.massOf(i));
    }
    EXPECT_EQ(read.stats.steps, made.stats.steps);
    EXPECT_EQ(read.stats.contacts_per_particle, made.stats.contacts_per_particle);

    DenseBedSpec other = spec;
    other.seed = spec.seed + 1;
    const DenseBed remade = loadOrMakeDenseBed(other, path, [&](const std::string&) { ++logged; });
    EXPECT_GT(logged, 0);
    EXPECT_NE(remade.particles.position[0].x, made.particles.position[0].x);
}

std::uint64_t bedHash(const Particles& p) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    auto mix = [&](double c) {
        const auto bits = std::bit_cast<std::uint64_t>(c);
        for (int k = 0; k < 8; ++k) {
            hash = (hash ^ ((bits >> (8 * k)) & 0xffu)) * 0x100000001b3ull;
        }
    };
    for (const Vec3& x : p.position) {
        for (const double c : {x.x, x.y, x.z}) {
            mix(c);
        }
    }
    for (const double t : p.temperature) {
        mix(t);
    }
    return hash;
}

TEST(Benchmark, ReportsWhatAnIndependentRunOfTheSameStepsGives) {
    test::TempDir dir("bench");
    BenchmarkOptions options;
    options.particles = {20};
    // A column three radii wide: the spheres stack, so there are pair contacts to count.
    options.bed_spec.container_radius = 0.006;
    options.threads = {1, 2};
    options.steps = 300;
    options.repeats = 2;
    options.bed_file = (dir / "bed-{N}.csv").string();
    std::FILE* sink = std::tmpfile();
    const std::vector<BenchmarkResult> results = runBenchmark(options, sink);
    std::fclose(sink);
    ASSERT_EQ(results.size(), 2u);

    DenseBedSpec spec = options.bed_spec;
    spec.count = 20;
    const DenseBed bed = loadOrMakeDenseBed(spec, dir / "bed-20.csv");
    Particles p = bed.particles;
    Walls walls = bed.walls;
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(bed.materials.front(), spec.radius);
    DemSolver solver(p, walls, bed.materials, settings);
    const std::size_t builds_before = solver.neighbors().builds();
    solver.run(options.steps);
    const auto n = static_cast<double>(p.size());
    std::size_t least_bytes = 0;
    p.forEachArray([&](const auto& a) { least_bytes += a.size() * sizeof(a.front()); });
    least_bytes +=
        solver.neighbors().pairEntries() * (sizeof(TangentialHistory) + sizeof(std::uint32_t));
    double kinetic = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& v = p.velocity[i];
        kinetic += 0.5 * p.massOf(i) * (v.x * v.x + v.y * v.y + v.z * v.z);
    }
    for (const BenchmarkResult& r : results) {
        EXPECT_DOUBLE_EQ(r.kinetic_energy, kinetic);
        EXPECT_EQ(r.checksum, bedHash(p));
        EXPECT_TRUE(r.repeats_agree);
        EXPECT_DOUBLE_EQ(r.dt, settings.dt);
        EXPECT_DOUBLE_EQ(r.contacts_per_particle, 2.0 * static_cast<double>(touchingPairs(p)) / n);
        EXPECT_GT(r.contacts_per_particle, 1.0); // a stacked column, so the check has teeth
        EXPECT_EQ(r.rebuilds, solver.neighbors().builds() - builds_before);
        EXPECT_GE(r.bytes_per_particle * n, static_cast<double>(least_bytes));
    }
}

// Two copies of the material, the spheres alternating: the contact pass looks the constants up
// per pair (its path for several materials), but the physics is the same, so the run must be
// too, bit for bit, with heat (the checksum hashes positions and temperatures).
TEST(Benchmark, TwoCopiesOfTheMaterialRunTheSameStepsBitForBit) {
    test::TempDir dir("bench-materials");
    BenchmarkOptions options;
    options.particles = {20};
    options.bed_spec.container_radius = 0.006; // a stacked column, as above
    options.threads = {1};
    options.steps = 300;
    options.repeats = 1;
    options.heat = true;
    options.bed_file = (dir / "bed-{N}.csv").string();
    std::FILE* sink = std::tmpfile();
    const std::vector<BenchmarkResult> one = runBenchmark(options, sink);
    options.materials = 2;
    const std::vector<BenchmarkResult> two = runBenchmark(options, sink);
    std::fclose(sink);
    ASSERT_EQ(one.size(), 1u);
    ASSERT_EQ(two.size(), 1u);
    EXPECT_GT(one[0].contacts_per_particle, 1.0);
    EXPECT_EQ(two[0].checksum, one[0].checksum);
    EXPECT_EQ(two[0].kinetic_energy, one[0].kinetic_energy);
}

TEST(Benchmark, RefusesSeveralSizesSharingOneBedFile) {
    BenchmarkOptions options;
    options.particles = {10, 20};
    options.bed_file = "bed.csv";
    EXPECT_THROW(runBenchmark(options, nullptr), Error);
}

} // namespace
} // namespace tdem
