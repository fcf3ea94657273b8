#include "tdem/contact/HertzMindlin.hpp"

#include "tdem/contact/ContactParameters.hpp"
#include "tdem/core/SimdDoubles.hpp"

#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace tdem {
namespace {

/// Glass on glass from the paper's Table 1 (E 5e10, sigma 0.2, e 0.865, mu 0.3), constants written
/// out by hand: E* = E / (2 (1 - 0.04)), G* = E / (4 (1.8)(1.2)), alpha from ln(0.865) (see
/// ContactParametersTest for the digits).
ContactParameters glass() {
    ContactParameters p;
    p.effective_modulus = 5.0e10 / 1.92;
    p.effective_shear_modulus = 5.0e10 / 8.64;
    p.damping_ratio = 0.10311410095713042;
    p.friction = 0.3;
    return p;
}

/// Two 2 mm glass beads: R* = 1 mm, m* = half of 2500 * 4/3 pi (2 mm)^3.
constexpr double kRadius = 0.001;
const double kMass = 0.5 * 2500.0 * 4.0 / 3.0 * std::numbers::pi * 8e-9;

Vec3 unit(const Vec3& v) {
    return v / norm(v);
}

/// The law behind a call the optimiser cannot see through: with the inputs known at compile time,
/// each inlined copy would be folded differently (a product rounded here, fused into an FMA
/// there), which says nothing about the law. The solver runs one compiled body on run-time data.
[[gnu::noinline]] ContactForce evaluate(const ContactParameters& p, const ContactKinematics& k,
                                        double dt, TangentialHistory& history) {
    return hertzMindlin(p, k, dt, history);
}

void expectBitwiseEqual(const Vec3& a, const Vec3& b) {
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
}

TEST(HertzMindlin, SwappingBodiesNegatesForceBitwise) {
    // Swapping i and j flips n, the relative velocity and the tangential spring. Every operation
    // in the law is odd or even under that flip and IEEE rounding is symmetric under negation, so
    // the force must be the exact negative: Newton's third law holds to the last bit. Checked
    // sticking, sliding (spring beyond the Coulomb limit) and unloading (spring scaled down).
    const Vec3 n = unit({0.3, -0.5, 0.81});
    const Vec3 v{0.021, 0.013, -0.034};
    for (const double spring_scale : {1e-2, 10.0}) {
        for (const double previous_overlap : {1e-6, 3e-6}) {
            const Vec3 s0 = Vec3{0.4, 0.7, -0.2} * spring_scale;
            TangentialHistory h_ij{s0, previous_overlap};
            TangentialHistory h_ji{-s0, previous_overlap};
            const ContactForce f_ij = evaluate(glass(), {n, 2e-6, v, kRadius, kMass}, 1e-7, h_ij);
            const ContactForce f_ji = evaluate(glass(), {-n, 2e-6, -v, kRadius, kMass}, 1e-7, h_ji);
            expectBitwiseEqual(f_ji.force, -f_ij.force);
            expectBitwiseEqual(f_ji.tangential, -f_ij.tangential);
            EXPECT_EQ(f_ji.normal_force, f_ij.normal_force);
            expectBitwiseEqual(h_ji.spring_force, -h_ij.spring_force);
            EXPECT_EQ(h_ji.overlap, h_ij.overlap);
        }
    }
    // The contact-point velocity flips too (lever arms and spins swap with the bodies).
    const Vec3 wi{10.0, -3.0, 4.0};
    const Vec3 wj{-2.0, 8.0, 1.0};
    const Vec3 vi{0.1, 0.2, 0.3};
    const Vec3 vj{-0.3, 0.05, 0.2};
    expectBitwiseEqual(contactVelocity(vj, vi, wj, wi, 0.002, 0.0015, -n),
                       -contactVelocity(vi, vj, wi, wj, 0.0015, 0.002, n));
}

TEST(HertzMindlin, ContactVelocityOfRollingAndSpinning) {
    // Sphere i (R 1 mm) on top of j (R 2 mm), n = +z. i rolls without slipping on a fixed j when
    // v_i = w_i x (R_i n): w_i = (0, 100, 0) -> v_i = (0.1, 0, 0); the contact point is at rest.
    const Vec3 n{0.0, 0.0, 1.0};
    const Vec3 rolling =
        contactVelocity({0.1, 0.0, 0.0}, {}, {0.0, 100.0, 0.0}, {}, 0.001, 0.002, n);
    EXPECT_NEAR(norm(rolling), 0.0, 1e-17);
    // Spin about the normal moves no contact point; a pure j spin about y moves j's top point by
    // w x (R_j n) = (0.2, 0, 0), so i's point moves by -0.2 relative to it.
    expectBitwiseEqual(contactVelocity({}, {}, {0.0, 0.0, 50.0}, {}, 0.001, 0.002, n), Vec3{});
    const Vec3 j_spin = contactVelocity({}, {}, {}, {0.0, 100.0, 0.0}, 0.001, 0.002, n);
    EXPECT_NEAR(j_spin.x, -0.2, 1e-16);
    EXPECT_EQ(j_spin.y, 0.0);
    EXPECT_EQ(j_spin.z, 0.0);
}

TEST(HertzMindlin, NormalForceMatchesHandValue) {
    // d = 2 um, no damping motion: F_n = 4/3 E* sqrt(R*) d^1.5
    //   = 4/3 * 2.6041667e10 * 0.031622777 * 2.8284271e-9 = 3.1056500 N (by hand).
    TangentialHistory h;
    const ContactForce f = hertzMindlin(glass(), {{0, 0, 1}, 2e-6, {}, kRadius, kMass}, 1e-7, h);
    EXPECT_NEAR(f.normal_force, 3.1056500, 1e-6);
    EXPECT_NEAR(f.force.z, 3.1056500, 1e-6);
    EXPECT_EQ(f.force.x, 0.0);
    // Approaching at 0.1 m/s adds eta_n v with eta_n = alpha sqrt(m* K_n) d^(1/4):
    // m* = 4.1887902e-5, K_n = 1.0980131e9, sqrt = 214.46087, d^(1/4) = 0.037606031,
    // eta_n = 0.10311410 * 214.46087 * 0.037606031 = 0.83161750 N s/m -> +0.083161750 N.
    h = {};
    const ContactForce damped =
        hertzMindlin(glass(), {{0, 0, 1}, 2e-6, {0, 0, -0.1}, kRadius, kMass}, 1e-7, h);
    EXPECT_NEAR(damped.normal_force - f.normal_force, 0.083161750, 1e-8);
}

TEST(HertzMindlin, ElasticNormalForceIsEnergyDerivative) {
    // F_n = dU/d(overlap) at rest with no spring (the force on i is -grad_i U = +n dU/dd since
    // d decreases as i moves along n). Central difference with h = 1e-3 d: truncation
    // (h/d)^2 / 8 ~ 1.3e-7 relative, rounding ~1e-13; tolerance 1e-6 relative.
    const ContactParameters p = glass();
    for (const double d : {1e-8, 3e-7, 2e-5}) {
        TangentialHistory h;
        const ContactForce f = hertzMindlin(p, {{0, 0, 1}, d, {}, kRadius, kMass}, 1e-7, h);
        const double step = 1e-3 * d;
        const double dudd = (contactElasticEnergy(p, d + step, kRadius, {}) -
                             contactElasticEnergy(p, d - step, kRadius, {})) /
                            (2.0 * step);
        EXPECT_NEAR(f.normal_force, dudd, 1e-6 * dudd) << "overlap " << d;
    }
}

TEST(HertzMindlin, SpringIncrementIsStiffnessTimesSlip) {
    // Below the Coulomb limit at constant overlap: dF_s = -K_t v_t dt and F_t = F_s - eta_t v_t,
    // with K_t = 8 G* sqrt(R* d) = 8 * 5.787037e9 * 4.472136e-5 = 2.0704333e6 N/m and
    // eta_t = alpha sqrt(2/3 m* K_t) = 0.10311410 * sqrt(5.7817e1) = 0.78405 N s/m (by hand).
    const ContactParameters p = glass();
    const double d = 2e-6;
    const Vec3 v{0.01, -0.02, 0.0};
    const double dt = 1e-6;
    TangentialHistory h{{0.1, 0.05, 0.0}, d};
    const ContactForce f = hertzMindlin(p, {{0, 0, 1}, d, v, kRadius, kMass}, dt, h);
    ASSERT_LT(norm(f.tangential), p.friction * f.normal_force);
    const double kt = 2.0704333e6;
    EXPECT_NEAR(h.spring_force.x, 0.1 - kt * 0.01 * dt, 1e-8);
    EXPECT_NEAR(h.spring_force.y, 0.05 + kt * 0.02 * dt, 1e-8);
    EXPECT_EQ(h.spring_force.z, 0.0);
    EXPECT_EQ(h.overlap, d);
    const double eta_t = 0.10311410095713042 * std::sqrt(2.0 / 3.0 * kMass * kt);
    EXPECT_NEAR(eta_t, 0.78405, 1e-5);
    EXPECT_NEAR(f.tangential.x, h.spring_force.x - eta_t * 0.01, 1e-9);
    EXPECT_NEAR(f.tangential.y, h.spring_force.y + eta_t * 0.02, 1e-9);
}

TEST(HertzMindlin, UnloadingScalesSpringWithStiffness) {
    // When the overlap falls from d0 to d, the spring is scaled by K_t(d)/K_t(d0) = sqrt(d/d0),
    // so it vanishes with the contact; loading leaves it unchanged (friction raised: no cap).
    ContactParameters p = glass();
    p.friction = 1e9;
    TangentialHistory unloading{{0.2, 0.0, 0.0}, 4e-6};
    hertzMindlin(p, {{0, 0, 1}, 1e-6, {}, kRadius, kMass}, 1e-7, unloading);
    EXPECT_NEAR(unloading.spring_force.x, 0.2 * 0.5, 1e-16);
    EXPECT_EQ(unloading.overlap, 1e-6);
    TangentialHistory loading{{0.2, 0.0, 0.0}, 1e-6};
    hertzMindlin(p, {{0, 0, 1}, 4e-6, {}, kRadius, kMass}, 1e-7, loading);
    EXPECT_EQ(loading.spring_force.x, 0.2);
}

TEST(HertzMindlin, CoulombCapHoldsAndHistoryReproducesCappedForce) {
    const ContactParameters p = glass();
    const double d = 2e-6;
    const double dt = 1e-7;
    const Vec3 n = unit({0.1, 0.2, 1.0});
    const Vec3 v{0.3, -0.2, 0.05};
    // A spring of 5 N in the tangent plane: far beyond mu F_n = 0.93 N.
    TangentialHistory h{cross(n, Vec3{1.0, 0.0, 0.0}) * 5.0, d};
    const ContactForce f = hertzMindlin(p, {n, d, v, kRadius, kMass}, dt, h);
    const double ft = norm(f.tangential);
    EXPECT_NEAR(ft, p.friction * f.normal_force, 1e-14 * ft);
    EXPECT_LE(ft, p.friction * f.normal_force * (1.0 + 1e-15));
    EXPECT_NEAR(dot(f.tangential, n), 0.0, 1e-15 * ft);
    // With eta_t computed here, the stored spring minus the dashpot is the capped force, so a
    // re-stick starts from the Coulomb limit.
    const double kt = 8.0 * p.effective_shear_modulus * std::sqrt(kRadius * d);
    const double eta_t = p.damping_ratio * std::sqrt(2.0 / 3.0 * kMass * kt);
    const Vec3 vt = v - n * dot(v, n);
    const Vec3 reproduced = h.spring_force - vt * eta_t;
    EXPECT_NEAR(reproduced.x, f.tangential.x, 1e-14 * ft);
    EXPECT_NEAR(reproduced.y, f.tangential.y, 1e-14 * ft);
    EXPECT_NEAR(reproduced.z, f.tangential.z, 1e-14 * ft);
}

TEST(HertzMindlin, SteadySlidingStaysAtCoulombLimitOpposingSlip) {
    // From a fresh contact, slip at 3 m/s: the dashpot alone (eta_t v_t ~ 2.4 N) exceeds
    // mu F_n = 0.93 N, so every step is capped and the force opposes the slip.
    const ContactParameters p = glass();
    const Vec3 n{0.0, 0.0, 1.0};
    const Vec3 v{3.0, 0.0, 0.0};
    TangentialHistory h;
    for (int step = 0; step < 5; ++step) {
        const ContactForce f = hertzMindlin(p, {n, 2e-6, v, kRadius, kMass}, 1e-7, h);
        EXPECT_NEAR(f.tangential.x, -p.friction * f.normal_force, 1e-15) << "step " << step;
        EXPECT_EQ(f.tangential.y, 0.0);
        EXPECT_EQ(f.tangential.z, 0.0);
    }
}

TEST(HertzMindlin, SpringIsRotatedIntoTangentPlaneKeepingLength) {
    // A spring left from a contact whose normal has since tilted: the law must project it onto
    // the new tangent plane and restore its length (a rigid rotation) before adding slip. With
    // zero velocity nothing is added; friction is raised so the cap does not rescale it, and the
    // overlap is unchanged so the unloading scale is 1.
    ContactParameters p = glass();
    p.friction = 1e9;
    const Vec3 n = unit({0.2, -0.4, 1.0});
    const Vec3 old{0.3, 0.1, 0.2};
    TangentialHistory h{old, 2e-6};
    hertzMindlin(p, {n, 2e-6, {}, kRadius, kMass}, 1e-7, h);
    const Vec3& s = h.spring_force;
    EXPECT_NEAR(dot(s, n), 0.0, 1e-15 * norm(old));
    EXPECT_NEAR(norm(s), norm(old), 1e-15 * norm(old));
    // Direction: the projection of the old spring, n x (old x n), normalised.
    const Vec3 expected = unit(cross(n, cross(old, n))) * norm(old);
    EXPECT_NEAR(s.x, expected.x, 1e-15 * norm(old));
    EXPECT_NEAR(s.y, expected.y, 1e-15 * norm(old));
    EXPECT_NEAR(s.z, expected.z, 1e-15 * norm(old));
    // A spring along the new normal has no tangential part left: it is dropped, not blown up
    // from rounding noise to its old length in a random direction.
    TangentialHistory along{n * 0.3, 2e-6};
    hertzMindlin(p, {n, 2e-6, {}, kRadius, kMass}, 1e-7, along);
    EXPECT_LT(norm(along.spring_force), 1e-12);
}

TEST(HertzMindlin, NormalForceIsClampedAtZero) {
    // Separating fast (v_n = +5 m/s): K_n d^1.5 - eta_n v_n < 0, but the law never pulls.
    // eta_n v_n = 0.83161750 * 5 = 4.16 N > 3.11 N elastic (values from NormalForceMatchesHand).
    TangentialHistory h{{0.1, 0.0, 0.0}, 2e-6};
    const ContactForce f =
        hertzMindlin(glass(), {{0, 0, 1}, 2e-6, {0.01, 0.0, 5.0}, kRadius, kMass}, 1e-7, h);
    EXPECT_EQ(f.normal_force, 0.0);
    // No normal force means no friction either: the whole force vanishes.
    expectBitwiseEqual(f.force, Vec3{});
    expectBitwiseEqual(f.tangential, Vec3{});
}

TEST(HertzMindlin, ElasticEnergyHandValue) {
    // U = 2/5 K_n d^2.5 + |F_s|^2 / (2 K_t) with d = 2 um, F_s = 0.2 N:
    // 0.4 * 1.0980131e9 * 5.6568542e-15 = 2.4845200e-6 J; 0.04 / (2 * 2.0704333e6) = 9.6597e-9 J.
    EXPECT_NEAR(contactElasticEnergy(glass(), 2e-6, kRadius, {{0.0, 0.2, 0.0}, 2e-6}),
                2.4845200e-6 + 9.6598e-9, 1e-13);
}

#ifdef TDEM_SIMD_DOUBLES8

// The library's square root of eight lanes is an unmasked intrinsic that GCC 12 warns of
// (bug 105593; see PairForceKernelAvx512.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

/// ContactConstants' fields in eight lanes: eight material pairs at once.
struct ConstantLanes {
    Doubles8 normal_factor;
    Doubles8 shear_factor;
    Doubles8 damping_ratio;
    Doubles8 tangential_damping;
    Doubles8 friction;
};

[[gnu::noinline]] ContactForce evaluateOne(const ContactConstants& c, const ContactKinematics& k,
                                           double root, double dt, TangentialHistory& history) {
    return hertzMindlin(c, k, root, dt, history);
}

[[gnu::noinline]] BasicContactForce<Doubles8>
evaluateEight(const ConstantLanes& c, const BasicContactKinematics<Doubles8>& k,
              const Doubles8& root, double dt, BasicTangentialHistory<Doubles8>& history) {
    return hertzMindlin(c, k, root, dt, history);
}

TEST(HertzMindlin, EightLanesAreEightScalarCallsBitwise) {
    // The vector pair loop runs the law's source for eight lanes; each lane must be what the
    // scalar instantiation computes for its contact, bit for bit (every select of the law taken
    // both ways across the lanes): loading, unloading, sticking, sliding, a cleared history, a
    // separating contact (clamped normal force), and two materials alternating.
    std::array<ContactKinematics, 8> k;
    std::array<TangentialHistory, 8> h;
    std::array<ContactConstants, 8> c;
    for (std::size_t l = 0; l < 8; ++l) {
        ContactParameters p = glass();
        p.friction = l % 2 == 0 ? 0.3 : 0.5;
        p.effective_modulus *= l % 2 == 0 ? 1.0 : 0.4;
        c[l] = ContactConstants(p);
        const double d = 1e-6 * (1.0 + 0.37 * static_cast<double>(l));
        const Vec3 n = unit({0.3 + 0.1 * static_cast<double>(l), -0.5, 0.81});
        const Vec3 v{0.021 * static_cast<double>(l), 0.013, l == 5 ? 3.0 : -0.034};
        k[l] = {n, d, l == 6 ? n * 20.0 : v, kRadius, kMass};
        const Vec3 spring = cross(n, Vec3{1.0, 0.2, 0.0}) * (l == 3 ? 5.0 : 0.01);
        h[l] =
            l == 2 ? TangentialHistory{} : TangentialHistory{spring, d * (l % 3 == 0 ? 1.3 : 0.8)};
    }
    const auto lanes = [](auto field) {
        std::array<double, 8> values{};
        for (std::size_t l = 0; l < 8; ++l) {
            values[l] = field(l);
        }
        return Doubles8::load_unaligned(values.data());
    };
    const auto lanes3 = [&](auto field) {
        return Lanes3<Doubles8>{lanes([&](std::size_t l) { return field(l).x; }),
                                lanes([&](std::size_t l) { return field(l).y; }),
                                lanes([&](std::size_t l) { return field(l).z; })};
    };
    const ConstantLanes c8{lanes([&](std::size_t l) { return c[l].normal_factor; }),
                           lanes([&](std::size_t l) { return c[l].shear_factor; }),
                           lanes([&](std::size_t l) { return c[l].damping_ratio; }),
                           lanes([&](std::size_t l) { return c[l].tangential_damping; }),
                           lanes([&](std::size_t l) { return c[l].friction; })};
    const BasicContactKinematics<Doubles8> k8{
        lanes3([&](std::size_t l) { return k[l].normal; }),
        lanes([&](std::size_t l) { return k[l].overlap; }),
        lanes3([&](std::size_t l) { return k[l].relative_velocity; }),
        lanes([&](std::size_t l) { return k[l].effective_radius; }),
        lanes([&](std::size_t l) { return k[l].effective_mass; })};
    BasicTangentialHistory<Doubles8> h8{lanes3([&](std::size_t l) { return h[l].spring_force; }),
                                        lanes([&](std::size_t l) { return h[l].overlap; })};
    const Doubles8 root8 = sqrt(k8.effective_radius * k8.overlap);
    const double dt = 1e-7;
    const BasicContactForce<Doubles8> f8 = evaluateEight(c8, k8, root8, dt, h8);

    int sliding = 0, unloading = 0, clamped = 0;
    for (std::size_t l = 0; l < 8; ++l) {
        TangentialHistory one = h[l];
        const ContactForce f = evaluateOne(c[l], k[l], std::sqrt(kRadius * k[l].overlap), dt, one);
        const auto lane = [&](const Lanes3<Doubles8>& v) {
            return Vec3{v.x.get(l), v.y.get(l), v.z.get(l)};
        };
        expectBitwiseEqual(lane(f8.force), f.force);
        expectBitwiseEqual(lane(f8.tangential), f.tangential);
        EXPECT_EQ(f8.normal_force.get(l), f.normal_force);
        expectBitwiseEqual(lane(h8.spring_force), one.spring_force);
        EXPECT_EQ(h8.overlap.get(l), one.overlap);
        sliding += norm(f.tangential) >= c[l].friction * f.normal_force * (1.0 - 1e-12);
        unloading += k[l].overlap < h[l].overlap;
        clamped += f.normal_force == 0.0;
    }
    EXPECT_GE(sliding, 2);
    EXPECT_LE(sliding, 6);
    EXPECT_GE(unloading, 2);
    EXPECT_GE(clamped, 1);
}

#pragma GCC diagnostic pop

#else

TEST(HertzMindlin, EightLanesAreEightScalarCallsBitwise) {
    GTEST_SKIP() << "this build has no AVX-512: the law is instantiated for double only";
}

#endif

} // namespace
} // namespace tdem
