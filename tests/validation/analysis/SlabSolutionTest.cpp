// The analytical 1D solution (paper Appendix A) against an independent Crank-Nicolson solution
// of the heat equation, its own boundary and initial conditions, and the characteristic time.
#include "tdem/analysis/SlabSolution.hpp"

#include "tdem/analysis/CharacteristicTime.hpp"
#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

namespace tdem {
namespace {

using std::numbers::pi;

// The paper's two cases (Sec. 4.3): 500/300 K walls, 400 K start; 500/400 K walls, 300 K start.
const Slab1D case_one{1.0, 500.0, 300.0, 400.0};
const Slab1D case_two{1.0, 500.0, 400.0, 300.0};

/// Crank-Nicolson for T_t = alpha T_xx on `cells` equal cells, Dirichlet walls, started with
/// four backward-Euler half steps (Rannacher) so that the jump between wall and initial
/// temperature does not ring. Returns the nodal values at `t_end` (t_end / dt steps).
std::vector<double> crankNicolson(const Slab1D& slab, double alpha, int cells, double dt,
                                  double t_end) {
    const int n = cells + 1;
    const double h = slab.length / cells;
    std::vector<double> u(n, slab.initial_temperature);
    u[0] = slab.bottom_temperature;
    u[n - 1] = slab.top_temperature;
    // Solves (1 + 2 theta r) u_i - theta r (u_{i-1} + u_{i+1}) = rhs_i by the Thomas algorithm.
    const auto step = [&](double tau, double theta) {
        const double r = alpha * tau / (h * h);
        std::vector<double> rhs(n);
        rhs[0] = u[0];
        rhs[n - 1] = u[n - 1];
        for (int i = 1; i < n - 1; ++i) {
            rhs[i] = u[i] + (1.0 - theta) * r * (u[i - 1] - 2.0 * u[i] + u[i + 1]);
        }
        std::vector<double> c(n, 0.0);
        std::vector<double> d(n, 0.0);
        d[0] = rhs[0];
        for (int i = 1; i < n - 1; ++i) {
            const double lower = -theta * r;
            const double diagonal = 1.0 + 2.0 * theta * r - lower * c[i - 1];
            c[i] = -theta * r / diagonal;
            d[i] = (rhs[i] - lower * d[i - 1]) / diagonal;
        }
        u[n - 1] = rhs[n - 1];
        for (int i = n - 2; i >= 1; --i) {
            u[i] = d[i] - c[i] * u[i + 1];
        }
    };
    const long steps = std::lround(t_end / dt);
    for (int k = 0; k < 4; ++k) {
        step(0.5 * dt, 1.0);
    }
    for (long k = 2; k < steps; ++k) {
        step(dt, 0.5);
    }
    return u;
}

TEST(SlabSolution, FourierCoefficientsAreTheSineSeriesOfTheInitialOffset) {
    // C_m = (2/L) int_0^L (T_init - v(x)) sin(m pi x / L) dx, by 20000-panel Simpson here.
    for (const Slab1D& slab : {case_one, case_two}) {
        for (int m = 1; m <= 6; ++m) {
            const int panels = 20000;
            const double h = slab.length / panels;
            double sum = 0.0;
            for (int k = 0; k <= panels; ++k) {
                const double x = k * h;
                const double weight = (k == 0 || k == panels) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
                sum += weight * (slab.initial_temperature - slabSteadyTemperature(slab, x)) *
                       std::sin(m * pi * x / slab.length);
            }
            const double integral = 2.0 / slab.length * sum * h / 3.0;
            EXPECT_NEAR(slabFourierCoefficient(slab, m), integral, 1e-9) << "m = " << m;
        }
    }
}

TEST(SlabSolution, MeetsBoundaryAndInitialConditions) {
    const double alpha = 2.3e-3;
    for (const Slab1D& slab : {case_one, case_two}) {
        for (const double t : {0.0, 1e-3, 0.5, 30.0, 1e4}) {
            EXPECT_EQ(slabTemperature(slab, alpha, 0.0, t), slab.bottom_temperature);
            EXPECT_EQ(slabTemperature(slab, alpha, slab.length, t), slab.top_temperature);
        }
        for (const double x : {1e-6, 0.1, 0.5, 0.77, 1.0 - 1e-6}) {
            EXPECT_EQ(slabTemperature(slab, alpha, x, 0.0), slab.initial_temperature);
            // Just after the start the interior away from the walls has not moved: at
            // Fo = 2.3e-9 the wall signal at 0.1 L is erfc(1000) = 0.
            if (x >= 0.1 && x <= 0.77) {
                EXPECT_NEAR(slabTemperature(slab, alpha, x, 1e-6), slab.initial_temperature, 1e-12);
            }
            // Long after, the steady line.
            EXPECT_NEAR(slabTemperature(slab, alpha, x, 1e4), slabSteadyTemperature(slab, x), 1e-9);
        }
    }
}

TEST(SlabSolution, FourierAndImageSeriesAgree) {
    // Two exact representations summed independently: they must agree to round-off where both
    // converge in reasonable terms (Fo from 1e-3 to 1).
    const double alpha = 1.0;
    for (const Slab1D& slab : {case_one, case_two}) {
        for (const double t : {1e-3, 0.01, 0.05, 0.2, 1.0}) {
            for (const double x : {0.01, 0.2, 0.5, 0.9, 0.999}) {
                EXPECT_NEAR(slabTemperature(slab, alpha, x, t, SlabSeries::fourier),
                            slabTemperature(slab, alpha, x, t, SlabSeries::images), 1e-10)
                    << "x = " << x << ", t = " << t;
            }
        }
    }
}

TEST(SlabSolution, EqualsCrankNicolson) {
    // Two CN runs, 200 cells with dt = 2e-5 and 400 cells with dt = 1e-5 (both O(h^2 + dt^2)):
    // their errors against the series must shrink 4x (second order, so the difference is the
    // scheme's, not the series'), and the Richardson value (4 fine - coarse) / 3 must match.
    // Measured: fine run 1.7e-3 K at Fo = 0.01, 1e-4 K at 0.3; extrapolated 7.6e-7 K at worst on
    // a 200 K range. Bounds: 2e-6 K extrapolated (1e-8 of the range), error ratio 4 +- 0.2.
    const double alpha = 1.0;
    for (const Slab1D& slab : {case_one, case_two}) {
        for (const double t_end : {0.01, 0.05, 0.3}) {
            const std::vector<double> coarse = crankNicolson(slab, alpha, 200, 2e-5, t_end);
            const std::vector<double> fine = crankNicolson(slab, alpha, 400, 1e-5, t_end);
            double worst = 0.0;
            double worst_fine = 0.0;
            double worst_coarse = 0.0;
            for (int i = 0; i <= 200; ++i) {
                const double x = i * slab.length / 200;
                const double exact = slabTemperature(slab, alpha, x, t_end);
                const double extrapolated = (4.0 * fine[2 * i] - coarse[i]) / 3.0;
                worst = std::max(worst, std::abs(extrapolated - exact));
                worst_fine = std::max(worst_fine, std::abs(fine[2 * i] - exact));
                worst_coarse = std::max(worst_coarse, std::abs(coarse[i] - exact));
            }
            EXPECT_LT(worst, 2e-6) << "t = " << t_end;
            EXPECT_LT(worst_fine, 2e-3) << "t = " << t_end;
            // Below ~1e-7 K the fine error is too close to the Richardson residual for a ratio.
            if (worst_fine > 1e-6) {
                EXPECT_NEAR(worst_coarse / worst_fine, 4.0, 0.2) << "t = " << t_end;
            }
        }
    }
}

TEST(SlabSolution, CharacteristicTimeClosedFormEqualsItsSeries) {
    // Integrating (A5) term by term: int_0^inf (T_s - T) dt = -sum C_m sin(m pi x/L) L^2/(m^2 pi^2
    // alpha); the series converges like 1/m^3 (200000 terms: tail < 1e-11 relative).
    const double alpha = 3.0e-3;
    for (const Slab1D& slab : {case_one, case_two}) {
        for (const double x : {0.13, 0.3, 0.5, 0.81}) {
            const double offset = slabSteadyTemperature(slab, x) - slab.initial_temperature;
            if (std::abs(offset) < 1e-9) {
                EXPECT_THROW(slabCharacteristicTime(slab, alpha, x), Error);
                continue;
            }
            double sum = 0.0;
            for (int m = 200000; m >= 1; --m) {
                sum += slabFourierCoefficient(slab, m) * std::sin(m * pi * x / slab.length) /
                       (static_cast<double>(m) * m);
            }
            const double series = -sum * slab.length * slab.length / (pi * pi * alpha) / offset;
            EXPECT_NEAR(slabCharacteristicTime(slab, alpha, x), series, 1e-9 * series);
        }
    }
    // Mid-height: L^2 / (8 alpha), independent of the temperatures.
    EXPECT_NEAR(slabCharacteristicTime(case_two, alpha, 0.5), 1.0 / (8.0 * alpha), 1e-12);
}

TEST(SlabSolution, CharacteristicTimeOfSampledHistoryMatchesClosedForm) {
    // The mid-height history of case two sampled every 1e-3 of the slowest decay time
    // 1 / (pi^2 alpha) up to 25 of them (the tail is then e^-25): the trapezoidal error is
    // ~ h^2/12 relative ~ 1e-7, so 1e-6 relative holds.
    const double alpha = 1.0;
    const double slowest = 1.0 / (pi * pi * alpha);
    std::vector<double> times;
    std::vector<double> history;
    for (int k = 0; k <= 25000; ++k) {
        times.push_back(k * 1e-3 * slowest);
        history.push_back(slabTemperature(case_two, alpha, 0.5, times.back()));
    }
    const CharacteristicTime tau = characteristicTime(times, history, 450.0, 300.0);
    EXPECT_NEAR(tau.tau, 1.0 / (8.0 * alpha), 1e-6 / (8.0 * alpha));
    EXPECT_LT(tau.tail_fraction, 1e-9);

    // Truncated at 3 decay times, the exponential tail restores it (late times are one mode).
    const std::size_t cut = 3001;
    const CharacteristicTime short_tau = characteristicTime(
        std::span(times).first(cut), std::span(history).first(cut), 450.0, 300.0);
    EXPECT_GT(short_tau.tail_fraction, 1e-3);
    EXPECT_NEAR(short_tau.tau, 1.0 / (8.0 * alpha), 1e-5 / (8.0 * alpha));
}

TEST(SlabSolution, RejectsPointsOutsideTheSlab) {
    EXPECT_THROW(slabTemperature(case_two, 1.0, -0.1, 1.0), Error);
    EXPECT_THROW(slabTemperature(case_two, 1.0, 0.5, -1.0), Error);
    EXPECT_THROW(slabTemperature(case_two, 0.0, 0.5, 1.0), Error);
    EXPECT_THROW(slabTemperature(Slab1D{}, 1.0, 0.0, 1.0), Error);
}

} // namespace
} // namespace tdem
