#include "tdem/solver/PairForceKernel.hpp"

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/core/Material.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace tdem {
namespace {

/// Spheres of radius 1 mm +- 10 % scattered in a box so small that most neighbours overlap
/// (some deeply), random velocities and spins, of material 0 or, with two materials, of either
/// at random; for each pair a random history: cleared, loading (old overlap smaller), unloading
/// (larger), and springs up to twice what friction allows, so that many contacts slide.
struct RandomPairs {
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> spin;
    std::vector<double> radius;
    std::vector<std::uint16_t> type;
    std::vector<std::uint32_t> owner;
    std::vector<std::uint32_t> neighbor;
    std::vector<TangentialHistory> history;
    std::array<double, 2> density{2500.0, 4000.0};

    RandomPairs(std::size_t spheres, std::uint16_t materials) {
        std::mt19937_64 random(20261215);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const auto vec = [&](double scale) {
            return Vec3{scale * unit(random), scale * unit(random), scale * unit(random)};
        };
        for (std::size_t s = 0; s < spheres; ++s) {
            position.push_back(vec(0.004));
            velocity.push_back(vec(0.1));
            spin.push_back(vec(100.0));
            radius.push_back(0.001 * (1.0 + 0.1 * unit(random)));
            type.push_back(static_cast<std::uint16_t>(random() % materials));
        }
        for (std::uint32_t i = 0; i < spheres; ++i) {
            for (std::uint32_t j = i + 1; j < spheres; ++j) {
                const double reach = radius[i] + radius[j];
                const double distance = norm(position[i] - position[j]);
                if (distance > 1.1 * reach) {
                    continue;
                }
                owner.push_back(i);
                neighbor.push_back(j);
                TangentialHistory h;
                if (owner.size() % 4 != 0) {
                    // About twice what friction allows (mu = 0.3 times the Hertz force, its
                    // stiffness ~8e8 N/m^1.5 here) at most.
                    const double overlap = std::max(0.0, reach - distance);
                    h.spring_force = vec(0.6 * 8e8 * overlap * std::sqrt(overlap));
                    h.overlap = overlap * (1.0 + 0.2 * unit(random));
                }
                history.push_back(h);
            }
        }
    }
};

/// The chunk's outputs of one run of the pair loop.
struct Outputs {
    explicit Outputs(std::size_t n) : fx(n), fy(n), fz(n), ax(n), ay(n), az(n), conductance(n) {}
    std::vector<double> fx, fy, fz, ax, ay, az, conductance;
    PairForceArrays arrays(RandomPairs& pairs, std::vector<TangentialHistory>& history) {
        return {pairs.position.data(),
                pairs.velocity.data(),
                pairs.spin.data(),
                pairs.radius.data(),
                pairs.density.data(),
                pairs.type.data(),
                pairs.neighbor.data(),
                history.data(),
                pairs.owner.data(),
                {fx.data(), fy.data(), fz.data()},
                {ax.data(), ay.data(), az.data()}};
    }
};

void expectSame(double a, double b, const std::string& what, std::size_t e) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
        << what << " of entry " << e << ": " << a << " vs " << b;
}

/// Entry e of two runs: force, torque axis and history. (Unused on a build without AVX-512.)
[[maybe_unused]] void expectSameEntry(const Outputs& a,
                                      const std::vector<TangentialHistory>& a_history,
                                      const Outputs& b,
                                      const std::vector<TangentialHistory>& b_history,
                                      std::size_t e, const std::string& run) {
    expectSame(a.fx[e], b.fx[e], "force x " + run, e);
    expectSame(a.fy[e], b.fy[e], "force y " + run, e);
    expectSame(a.fz[e], b.fz[e], "force z " + run, e);
    expectSame(a.ax[e], b.ax[e], "axis x " + run, e);
    expectSame(a.ay[e], b.ay[e], "axis y " + run, e);
    expectSame(a.az[e], b.az[e], "axis z " + run, e);
    const TangentialHistory& ha = a_history[e];
    const TangentialHistory& hb = b_history[e];
    expectSame(ha.spring_force.x, hb.spring_force.x, "spring x " + run, e);
    expectSame(ha.spring_force.y, hb.spring_force.y, "spring y " + run, e);
    expectSame(ha.spring_force.z, hb.spring_force.z, "spring z " + run, e);
    expectSame(ha.overlap, hb.overlap, "overlap " + run, e);
}

#ifdef TDEM_PAIR_FORCE_AVX512

/// The written-out AVX-512 loop against the loop of PairForceKernel.hpp run one entry at a time
/// (so never vectorised), bit for bit: force, torque axis, conductance and the new history (with
/// and without heat), over contacts that load, unload, slide, start from a cleared history, and
/// pairs that are apart. The entry count is not a multiple of 8, so the tail is checked too.
/// `materials` 1 or 2 (then glass and a denser, softer, rougher one, each sphere either).
template <bool kOneMaterial>
void expectWrittenOutLoopEqualsTheScalarLoop(std::uint16_t materials) {
    RandomPairs pairs(96, materials);
    const std::size_t count = pairs.owner.size() / 8 * 8 - 3;
    ASSERT_GT(count, 150u);
    Material other;
    other.density = pairs.density[1];
    other.youngs_modulus = 2e10;
    other.poisson_ratio = 0.3;
    other.restitution = 0.6;
    other.friction = 0.5;
    const std::array<Material, 2> library{Material{}, other};
    const ContactTable table(std::span<const Material>(library.data(), materials));
    const double dt = 1e-7;
    const std::array<double, 4> coefficient{1.7e3, 2.3e3, 2.3e3, 2.9e3}; // g per pair
    const double radius_factor = 0.75;

    std::vector<TangentialHistory> history = pairs.history;
    Outputs out(count);
    PairConductionArrays heat{radius_factor, coefficient.data(), materials, out.conductance.data()};
    pairForces(out.arrays(pairs, history), heat, table, dt, 0, count, kOneMaterial);
    // Without heat, the loop's other instance.
    std::vector<TangentialHistory> plain_history = pairs.history;
    Outputs plain(count);
    pairForces(plain.arrays(pairs, plain_history), PairConductionArrays{}, table, dt, 0, count,
               kOneMaterial);

    std::vector<TangentialHistory> expected_history = pairs.history;
    Outputs expected(count);
    PairForceArrays one = expected.arrays(pairs, expected_history);
    std::size_t touching = 0, unloading = 0, sliding = 0, cleared = 0, mixed = 0;
    for (std::size_t e = 0; e < count; ++e) {
        // Entry e as a chunk of one.
        one.owner = pairs.owner.data() + e;
        one.force = {&expected.fx[e], &expected.fy[e], &expected.fz[e]};
        one.axis = {&expected.ax[e], &expected.ay[e], &expected.az[e]};
        PairConductionArrays one_heat = heat;
        one_heat.conductance = &expected.conductance[e];
        detail::pairForceLoop<kOneMaterial, true>(one, one_heat, table, dt, e, 1);

        expectSameEntry(out, history, expected, expected_history, e, "with heat");
        expectSame(out.conductance[e], expected.conductance[e], "conductance", e);
        expectSameEntry(plain, plain_history, expected, expected_history, e, "without heat");

        // What the entry exercised: the normal force from the force's part along the normal.
        const std::uint32_t i = pairs.owner[e];
        const std::uint32_t j = pairs.neighbor[e];
        const Vec3 d = pairs.position[i] - pairs.position[j];
        const Vec3 n = d / norm(d);
        const Vec3 f{expected.fx[e], expected.fy[e], expected.fz[e]};
        if (expected_history[e].overlap > 0.0) {
            ++touching;
            unloading += expected_history[e].overlap < pairs.history[e].overlap;
            cleared += norm2(pairs.history[e].spring_force) == 0.0;
            mixed += pairs.type[i] != pairs.type[j];
            const double fn = dot(f, n);
            const double mu = table(pairs.type[i], pairs.type[j]).friction;
            sliding += std::abs(norm(f - n * fn) - mu * fn) < 1e-9 * fn;
        }
    }
    std::printf("%zu entries: %zu touching, %zu unloading, %zu sliding, %zu from a cleared "
                "history, %zu of two materials\n",
                count, touching, unloading, sliding, cleared, mixed);
    EXPECT_GT(touching, 60u);
    EXPECT_LT(touching, count - 20); // and some apart
    EXPECT_GT(unloading, 10u);
    EXPECT_GT(sliding, 10u);
    EXPECT_LT(sliding, touching - 20); // and some stick
    EXPECT_GT(cleared, 10u);
    if (materials > 1) {
        EXPECT_GT(mixed, 40u);
        EXPECT_LT(mixed, touching - 40);
    }
}

#endif

TEST(PairForceKernel, WrittenOutLoopEqualsTheScalarLoopBitwise) {
#ifndef TDEM_PAIR_FORCE_AVX512
    GTEST_SKIP() << "this build has no AVX-512: pairForces runs the loop it would be compared with";
#else
    expectWrittenOutLoopEqualsTheScalarLoop<true>(1);
#endif
}

TEST(PairForceKernel, WrittenOutLoopEqualsTheScalarLoopBitwiseWithTwoMaterials) {
#ifndef TDEM_PAIR_FORCE_AVX512
    GTEST_SKIP() << "this build has no AVX-512: pairForces runs the loop it would be compared with";
#else
    expectWrittenOutLoopEqualsTheScalarLoop<false>(2);
#endif
}

} // namespace
} // namespace tdem
