#include "tdem/analysis/PowerLawFit.hpp"

#include "tdem/core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

// The paper's pressures (bar) and a few more in between.
const std::vector<double> pressures{0.28, 2.0, 16.0, 40.0, 80.0, 155.0, 250.0, 405.0};

std::vector<double> sample(double a, double b, double c) {
    std::vector<double> y;
    for (const double p : pressures) {
        y.push_back(a * std::pow(p, b) + c);
    }
    return y;
}

TEST(PowerLawFit, RecoversThePaperGammaFit) {
    // Fig. 7: gamma = 0.01039 p^-0.2919 + 5.353e-4. Exact data: the fit is exact to round-off;
    // 1e-8 relative leaves room for the conditioning of a, c (they trade off at large p).
    const std::vector<double> y = sample(0.01039, -0.2919, 5.353e-4);
    const PowerLawFit fit = fitPowerLaw(pressures, y);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(fit.a, 0.01039, 1e-8 * 0.01039);
    EXPECT_NEAR(fit.b, -0.2919, 1e-8 * 0.2919);
    EXPECT_NEAR(fit.c, 5.353e-4, 1e-8 * 0.01039);
    EXPECT_LT(fit.rms_residual, 1e-14);
    EXPECT_NEAR(fit(16.0), 0.01039 * std::pow(16.0, -0.2919) + 5.353e-4, 1e-15);
}

TEST(PowerLawFit, RecoversThePaperTauFit) {
    // Fig. 10: tau = 1.945 p^0.1084 - 1.332, a weak exponent where a and c nearly trade off.
    const std::vector<double> y = sample(1.945, 0.1084, -1.332);
    const PowerLawFit fit = fitPowerLaw(pressures, y);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(fit.a, 1.945, 1e-7 * 1.945);
    EXPECT_NEAR(fit.b, 0.1084, 1e-7 * 0.1084);
    EXPECT_NEAR(fit.c, -1.332, 1e-7 * 1.332);
}

TEST(PowerLawFit, FiveThePaperPointsOnly) {
    const std::vector<double> p{0.28, 16.0, 80.0, 155.0, 405.0};
    std::vector<double> y;
    for (const double value : p) {
        y.push_back(1.945 * std::pow(value, 0.1084) - 1.332);
    }
    const PowerLawFit fit = fitPowerLaw(p, y);
    EXPECT_NEAR(fit.b, 0.1084, 1e-6 * 0.1084);
    EXPECT_NEAR(fit.a, 1.945, 1e-6 * 1.945);
}

TEST(PowerLawFit, NoisyDataIsTheLeastSquaresMinimum) {
    // With perturbed data the fit is a stationary point of the sum of squares: nudging any
    // parameter by 1e-4 relative must not lower it.
    std::vector<double> y = sample(0.01039, -0.2919, 5.353e-4);
    for (std::size_t i = 0; i < y.size(); ++i) {
        y[i] *= 1.0 + (i % 3 == 0 ? 0.03 : -0.02);
    }
    const PowerLawFit fit = fitPowerLaw(pressures, y);
    const auto rss = [&](double a, double b, double c) {
        double sum = 0.0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double r = y[i] - (a * std::pow(pressures[i], b) + c);
            sum += r * r;
        }
        return sum;
    };
    EXPECT_NEAR(rss(fit.a, fit.b, fit.c), fit.residual_sum_squares,
                1e-12 * fit.residual_sum_squares);
    for (const double s : {1.0 - 1e-4, 1.0 + 1e-4}) {
        EXPECT_GE(rss(fit.a * s, fit.b, fit.c), fit.residual_sum_squares);
        EXPECT_GE(rss(fit.a, fit.b * s, fit.c), fit.residual_sum_squares);
        EXPECT_GE(rss(fit.a, fit.b, fit.c * s), fit.residual_sum_squares);
    }
}

TEST(PowerLawFit, RejectsTooFewOrBadPoints) {
    const std::vector<double> p{1.0, 2.0};
    const std::vector<double> y{1.0, 2.0};
    EXPECT_THROW(fitPowerLaw(p, y), Error);
    const std::vector<double> p3{1.0, -2.0, 3.0};
    const std::vector<double> y3{1.0, 2.0, 3.0};
    EXPECT_THROW(fitPowerLaw(p3, y3), Error);
    const std::vector<double> same{2.0, 2.0, 2.0};
    EXPECT_THROW(fitPowerLaw(same, y3), Error);
}

} // namespace
} // namespace tdem
