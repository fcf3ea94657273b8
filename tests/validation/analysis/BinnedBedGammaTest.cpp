// The analysis chain on particle data: a random bed of the paper's size whose sphere temperatures
// follow the analytical solution at their centres is binned with partial volumes, and gamma and
// tau are recovered from the bins. The bins smear the profile over a bin height plus a diameter,
// so the recovery is not exact; the bound says how close the chain gets.
#include "tdem/analysis/CharacteristicTime.hpp"
#include "tdem/analysis/GammaFit.hpp"
#include "tdem/analysis/HeightBinning.hpp"
#include "tdem/analysis/SlabSolution.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace tdem {
namespace {

struct Bed {
    std::vector<Vec3> position;
    std::vector<double> radius;
};

Bed randomBed(double length, double container_radius, std::size_t count) {
    std::mt19937_64 rng(2019);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double r = 0.002;
    Bed bed;
    while (bed.position.size() < count) {
        const double x = (2.0 * unit(rng) - 1.0) * (container_radius - r);
        const double y = (2.0 * unit(rng) - 1.0) * (container_radius - r);
        if (x * x + y * y <= (container_radius - r) * (container_radius - r)) {
            bed.position.push_back({x, y, r + unit(rng) * (length - 2.0 * r)});
            bed.radius.push_back(r);
        }
    }
    return bed;
}

TEST(BinnedBed, RecoversGammaAndTauFromParticleTemperatures) {
    const Slab1D slab{0.14, 500.0, 400.0, 300.0};
    const Material solid;
    const double gamma = 0.0104;
    const double alpha = diffusivityFromGamma(gamma, solid);
    const Bed bed = randomBed(slab.length, 0.0305, 7500);
    const BinWeights weights = binVolumes(bed.position, bed.radius, HeightBins{0.0, 0.14, 28});

    const double unit = slab.length * slab.length / alpha;
    const std::vector<double> times{0.01 * unit, 0.03 * unit, 0.1 * unit, 0.3 * unit};
    std::vector<double> heights;
    for (std::size_t k = 0; k < weights.bins.count; ++k) {
        heights.push_back(weights.bins.centre(k));
    }
    std::vector<double> binned;
    std::vector<double> temperature(bed.position.size());
    for (const double t : times) {
        for (std::size_t s = 0; s < bed.position.size(); ++s) {
            temperature[s] = slabTemperature(slab, alpha, bed.position[s].z, t);
        }
        const std::vector<double> profile = binTemperature(weights, temperature);
        binned.insert(binned.end(), profile.begin(), profile.end());
    }
    const GammaFit fit = fitGamma(slab, solid, times, heights, binned);
    // Smearing over a 5 mm bin and a 4 mm sphere biases the profile by ~(h/L)^2 = 1.3e-3 of its
    // curvature term; measured gamma error 6.6e-4 relative (rms misfit 1.2 K). Bound 3e-3.
    EXPECT_NEAR(fit.gamma, gamma, 3e-3 * gamma);

    // tau from the mid-height section (one 5 mm bin centred at L/2) over time.
    const BinWeights section = binVolumes(bed.position, bed.radius, HeightBins{0.0675, 0.0725, 1});
    std::vector<double> history_times;
    std::vector<double> history;
    for (int k = 0; k <= 400; ++k) {
        const double t = k * 0.005 * unit;
        for (std::size_t s = 0; s < bed.position.size(); ++s) {
            temperature[s] = slabTemperature(slab, alpha, bed.position[s].z, t);
        }
        history_times.push_back(t);
        history.push_back(binTemperature(section, temperature)[0]);
    }
    // T_steady of the section as the workflow gets it: the steady profile binned the same way.
    for (std::size_t s = 0; s < bed.position.size(); ++s) {
        temperature[s] = slabSteadyTemperature(slab, bed.position[s].z);
    }
    const double steady = binTemperature(section, temperature)[0];
    const CharacteristicTime tau = characteristicTime(history_times, history, steady, 300.0);
    // Same smearing; measured 5.6e-4 relative below L^2 / (8 alpha). Bound 3e-3.
    const double expected = slabCharacteristicTime(slab, alpha, 0.07);
    EXPECT_NEAR(tau.tau, expected, 3e-3 * expected);
    EXPECT_LT(tau.tail_fraction, 1e-6); // the record runs to Fo = 2: steady, no extrapolation
}

} // namespace
} // namespace tdem
