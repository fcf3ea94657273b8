#include "tdem/analysis/GammaFit.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/solver/HeatSteady.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace tdem {
namespace {

// Synthetic binned profiles from the analytical solution at a known gamma: what an ideal TDEM run
// would produce. Table 1 material, a 0.14 m bed, 40 bins, the paper's Fig. 6b times scaled so the
// profiles span Fo ~ 0.003 ... 0.5 (the informative range).
struct Synthetic {
    Slab1D slab{0.14, 500.0, 400.0, 300.0};
    Material solid;
    std::vector<double> times;
    std::vector<double> heights;
    std::vector<double> temperatures;

    Synthetic(double gamma, const std::vector<double>& profile_times) : times(profile_times) {
        const double alpha = diffusivityFromGamma(gamma, solid);
        for (int b = 0; b < 40; ++b) {
            heights.push_back((b + 0.5) * slab.length / 40);
        }
        for (const double t : times) {
            for (const double x : heights) {
                temperatures.push_back(slabTemperature(slab, alpha, x, t));
            }
        }
    }
};

TEST(GammaFit, DiffusivityDefinition) {
    const Material glass; // kappa 205, rho 2500, c_p 900
    EXPECT_DOUBLE_EQ(diffusivityFromGamma(0.01, glass), 0.01 * 205.0 / (2500.0 * 900.0));
    EXPECT_DOUBLE_EQ(effectiveConductivity(2.0, 0.14, 0.003, 100.0), 2.0 * 0.14 / 0.3);
    EXPECT_DOUBLE_EQ(expectedGamma(1.2, 0.6, 205.0), 1.2 / (0.6 * 205.0));
}

TEST(GammaFit, RecoversKnownGamma) {
    for (const double gamma : {5.353e-4, 3.1e-3, 0.0104, 0.2}) {
        // Times chosen per gamma so that Fo runs ~0.005 ... 0.6.
        const double alpha = diffusivityFromGamma(gamma, Material{});
        const double unit = 0.14 * 0.14 / alpha;
        Synthetic data(gamma, {0.0, 0.005 * unit, 0.02 * unit, 0.1 * unit, 0.6 * unit});
        const GammaFit fit =
            fitGamma(data.slab, data.solid, data.times, data.heights, data.temperatures);
        EXPECT_NEAR(fit.gamma, gamma, 1e-6 * gamma);
        EXPECT_LT(fit.rms_residual, 1e-9);
        EXPECT_EQ(fit.points, 5u * 40u);
    }
}

TEST(GammaFit, SkipsEmptyBinsAndFitsThePaperTimes) {
    // The paper's Fig. 6b times (0.2 ... 7 s) with gamma chosen so these are informative, one bin
    // empty at every time.
    const double gamma = 40.0;
    Synthetic data(gamma, {0.2, 0.5, 1.0, 2.0, 3.5, 5.0, 7.0});
    for (std::size_t k = 0; k < data.times.size(); ++k) {
        data.temperatures[k * data.heights.size() + 3] = std::numeric_limits<double>::quiet_NaN();
    }
    const GammaFit fit =
        fitGamma(data.slab, data.solid, data.times, data.heights, data.temperatures);
    EXPECT_NEAR(fit.gamma, gamma, 1e-6 * gamma);
    EXPECT_EQ(fit.points, 7u * 39u);
}

TEST(GammaFit, NoisyDataGivesAStandardErrorThatCoversTheTruth) {
    // A deterministic +-0.5 K alternating perturbation: the fit moves little and its standard
    // error is of the size of the move (within 4 of them).
    const double gamma = 0.0104;
    const double alpha = diffusivityFromGamma(gamma, Material{});
    const double unit = 0.14 * 0.14 / alpha;
    Synthetic data(gamma, {0.01 * unit, 0.05 * unit, 0.2 * unit});
    for (std::size_t i = 0; i < data.temperatures.size(); ++i) {
        data.temperatures[i] += (i % 2 == 0 ? 0.5 : -0.5);
    }
    const GammaFit fit =
        fitGamma(data.slab, data.solid, data.times, data.heights, data.temperatures);
    EXPECT_NEAR(fit.gamma, gamma, 0.01 * gamma);
    EXPECT_GT(fit.gamma_std_error, 0.0);
    EXPECT_LT(std::abs(fit.gamma - gamma), 4.0 * fit.gamma_std_error);
    EXPECT_NEAR(fit.rms_residual, 0.5, 0.05);
}

TEST(GammaFit, SensitivityFlagsUninformativeData) {
    // Profiles at Fo ~ 0.02 ... 0.2 move by tens of K per e-fold of gamma; profiles all at
    // Fo >= 50 are steady to 1e-200 and carry no information.
    const double gamma = 0.0104;
    const double alpha = diffusivityFromGamma(gamma, Material{});
    const double unit = 0.14 * 0.14 / alpha;
    Synthetic informative(gamma, {0.02 * unit, 0.2 * unit});
    const GammaFit good = fitGamma(informative.slab, informative.solid, informative.times,
                                   informative.heights, informative.temperatures);
    EXPECT_GT(good.sensitivity, 5.0);
    Synthetic steady(gamma, {50.0 * unit, 80.0 * unit});
    const GammaFit flat =
        fitGamma(steady.slab, steady.solid, steady.times, steady.heights, steady.temperatures);
    EXPECT_LT(flat.sensitivity, 1e-6);
}

TEST(GammaFit, RejectsUnusableData) {
    Synthetic data(0.01, {0.0});
    EXPECT_THROW(fitGamma(data.slab, data.solid, data.times, data.heights, data.temperatures),
                 Error);
    const std::vector<double> times{1.0, 2.0};
    EXPECT_THROW(fitGamma(data.slab, data.solid, times, data.heights, data.temperatures), Error);
}

} // namespace
} // namespace tdem
