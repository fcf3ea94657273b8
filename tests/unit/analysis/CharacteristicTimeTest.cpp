#include "tdem/analysis/CharacteristicTime.hpp"

#include "tdem/core/Error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace tdem {
namespace {

TEST(CharacteristicTime, ExponentialApproachGivesItsTimeConstant) {
    // T = T_s - (T_s - T_init) exp(-t / t0): Eq. (41) gives exactly t0. Sampled from t = 0.5 t0
    // (the history is preceded by (0, T_init)) to 4 t0 every 0.01 t0, the exponential tail is
    // exact and the trapezoidal error is (0.01)^2 / 12 relative; the first, linearly
    // interpolated segment [0, 0.5 t0] adds (0.5)^2 / 12 of its share: computed below.
    const double t0 = 2.5;
    const double steady = 450.0;
    const double initial = 300.0;
    std::vector<double> times;
    std::vector<double> temperature;
    for (int k = 50; k <= 400; ++k) {
        times.push_back(k * 0.01 * t0);
        temperature.push_back(steady - (steady - initial) * std::exp(-k * 0.01));
    }
    const CharacteristicTime tau = characteristicTime(times, temperature, steady, initial);
    // Trapezoid over [0, 0.5 t0] of exp(-t/t0) by hand: 0.25 t0 (1 + e^-0.5); exact share
    // t0 (1 - e^-0.5). The rest: trapezoid of a geometric series, exact sum below.
    const double first = 0.25 * t0 * (1.0 + std::exp(-0.5));
    double rest = 0.0;
    for (int k = 50; k < 400; ++k) {
        rest += 0.005 * t0 * (std::exp(-k * 0.01) + std::exp(-(k + 1) * 0.01));
    }
    const double tail = t0 * std::exp(-4.0);
    EXPECT_NEAR(tau.tau, first + rest + tail, 1e-12 * t0);
    EXPECT_NEAR(tau.tail_fraction, tail / (first + rest + tail), 1e-12);
    // And the whole is t0 to the trapezoidal accuracy (first segment 1e-2, rest 1e-5 relative).
    EXPECT_NEAR(tau.tau, t0, 0.02 * t0);
}

TEST(CharacteristicTime, NoTailWhenTheHistoryOvershoots) {
    const std::vector<double> times{0.0, 1.0, 2.0};
    // Deviations T_s - T = 150, -10, +5 K: the last two change sign, so no exponential tail.
    const std::vector<double> temperature{300.0, 460.0, 445.0};
    const CharacteristicTime tau = characteristicTime(times, temperature, 450.0, 300.0);
    EXPECT_DOUBLE_EQ(tau.tau, (0.5 * (150.0 - 10.0) + 0.5 * (-10.0 + 5.0)) / 150.0);
    EXPECT_EQ(tau.tail_fraction, 0.0);
}

TEST(CharacteristicTime, NoTailForAPlateau) {
    // The history settles 0.05 K short of the given T_steady: the last two deviations barely
    // shrink (decay time far beyond the record), so no tail, and tau is the trapezoid sum.
    const std::vector<double> times{0.0, 10.0, 20.0, 30.0};
    const std::vector<double> temperature{300.0, 449.95, 449.95000001, 449.95000002};
    const CharacteristicTime tau = characteristicTime(times, temperature, 450.0, 300.0);
    const double d1 = 0.05;
    const double d2 = 450.0 - 449.95000001;
    const double d3 = 450.0 - 449.95000002;
    EXPECT_NEAR(tau.tau, 5.0 * ((150.0 + d1) + (d1 + d2) + (d2 + d3)) / 150.0, 1e-12);
    EXPECT_EQ(tau.tail_fraction, 0.0);
}

TEST(CharacteristicTime, RejectsBadHistories) {
    const std::vector<double> times{0.0, 1.0, 1.0};
    const std::vector<double> temperature{300.0, 400.0, 420.0};
    EXPECT_THROW(characteristicTime(times, temperature, 450.0, 300.0), Error);
    EXPECT_THROW(characteristicTime(std::span(times).first(1), std::span(temperature).first(1),
                                    450.0, 300.0),
                 Error);
    EXPECT_THROW(characteristicTime(times, temperature, 300.0, 300.0), Error);
}

} // namespace
} // namespace tdem
