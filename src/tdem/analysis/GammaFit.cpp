#include "tdem/analysis/GammaFit.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace tdem {
namespace {

struct Sample {
    double x;
    double t;
    double temperature;
};

class SlabMisfit {
public:
    SlabMisfit(const Slab1D& slab, std::vector<Sample> samples)
        : m_slab(slab), m_samples(std::move(samples)) {}

    /// Sum of squared residuals at alpha = exp(log_alpha).
    double operator()(double log_alpha) const {
        const double alpha = std::exp(log_alpha);
        double sum = 0.0;
        for (const Sample& s : m_samples) {
            const double r = s.temperature - slabTemperature(m_slab, alpha, s.x, s.t);
            sum += r * r;
        }
        return sum;
    }

    /// Sums of r J and J^2 for a Gauss-Newton step, J = dA/d(ln alpha) by central differences.
    std::pair<double, double> normalEquations(double log_alpha) const {
        constexpr double h = 1e-4; // O(h^2) = 1e-8 relative derivative error; the step converges
                                   // to the same minimum, only its rate depends on J.
        const double alpha = std::exp(log_alpha);
        const double up = std::exp(log_alpha + h);
        const double down = std::exp(log_alpha - h);
        double rj = 0.0;
        double jj = 0.0;
        for (const Sample& s : m_samples) {
            const double r = s.temperature - slabTemperature(m_slab, alpha, s.x, s.t);
            const double j =
                (slabTemperature(m_slab, up, s.x, s.t) - slabTemperature(m_slab, down, s.x, s.t)) /
                (2.0 * h);
            rj += r * j;
            jj += j * j;
        }
        return {rj, jj};
    }

    std::size_t size() const noexcept { return m_samples.size(); }

private:
    Slab1D m_slab;
    std::vector<Sample> m_samples;
};

/// Brent's minimisation (golden section with parabolic steps) of f on [a, b] to absolute
/// tolerance `tolerance` in the argument.
template <class F>
double brentMinimum(const F& f, double a, double b, double tolerance) {
    constexpr double golden = 0.3819660112501051; // (3 - sqrt 5) / 2
    double x = a + golden * (b - a);
    double w = x;
    double v = x;
    double fx = f(x);
    double fw = fx;
    double fv = fx;
    double d = 0.0;
    double e = 0.0;
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double middle = 0.5 * (a + b);
        const double tol1 = tolerance + 1e-12 * std::abs(x);
        const double tol2 = 2.0 * tol1;
        if (std::abs(x - middle) <= tol2 - 0.5 * (b - a)) {
            break;
        }
        bool golden_step = true;
        if (std::abs(e) > tol1) {
            const double r = (x - w) * (fx - fv);
            double q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0.0) {
                p = -p;
            }
            q = std::abs(q);
            if (std::abs(p) < std::abs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
                e = d;
                d = p / q;
                const double u = x + d;
                if (u - a < tol2 || b - u < tol2) {
                    d = middle > x ? tol1 : -tol1;
                }
                golden_step = false;
            }
        }
        if (golden_step) {
            e = (x >= middle ? a : b) - x;
            d = golden * e;
        }
        const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0.0 ? tol1 : -tol1);
        const double fu = f(u);
        if (fu <= fx) {
            (u >= x ? a : b) = x;
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            (u < x ? a : b) = u;
            if (fu <= fw || w == x) {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u;
                fv = fu;
            }
        }
    }
    return x;
}

} // namespace

double diffusivityFromGamma(double gamma, const Material& solid) noexcept {
    return gamma * solid.conductivity / (solid.density * solid.heat_capacity);
}

double expectedGamma(double effective_conductivity, double solid_fraction,
                     double particle_conductivity) noexcept {
    return effective_conductivity / (solid_fraction * particle_conductivity);
}

GammaFit fitGamma(const Slab1D& slab, const Material& solid, std::span<const double> times,
                  std::span<const double> heights, std::span<const double> temperatures) {
    if (temperatures.size() != times.size() * heights.size()) {
        throw Error("fitGamma: " + std::to_string(temperatures.size()) + " temperatures for " +
                    std::to_string(times.size()) + " times x " + std::to_string(heights.size()) +
                    " heights");
    }
    std::vector<Sample> samples;
    double earliest = std::numeric_limits<double>::infinity();
    double latest = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        for (std::size_t b = 0; b < heights.size(); ++b) {
            const double value = temperatures[k * heights.size() + b];
            if (std::isnan(value)) {
                continue;
            }
            if (!(heights[b] >= 0.0 && heights[b] <= slab.length) || !(times[k] >= 0.0)) {
                throw Error("fitGamma: height " + std::to_string(heights[b]) + " m or time " +
                            std::to_string(times[k]) + " s outside the slab 0 <= x <= " +
                            std::to_string(slab.length) + " m, t >= 0");
            }
            samples.push_back({heights[b], times[k], value});
            if (times[k] > 0.0 && heights[b] > 0.0 && heights[b] < slab.length) {
                earliest = std::min(earliest, times[k]);
                latest = std::max(latest, times[k]);
            }
        }
    }
    if (!(latest > 0.0)) {
        throw Error("fitGamma: no temperature inside the slab at a time t > 0 to fit");
    }
    const double length2 = slab.length * slab.length;
    const SlabMisfit misfit(slab, std::move(samples));

    // Scan: Fourier numbers from 1e-6 at the latest time to 1e3 at the earliest cover every
    // profile from untouched to steady; 16 points per decade keep the bracket narrow.
    const double log_low = std::log(1e-6 * length2 / latest);
    const double log_high = std::log(1e3 * length2 / earliest);
    const auto steps =
        static_cast<std::size_t>(std::ceil((log_high - log_low) / std::log(10.0) * 16));
    const double step = (log_high - log_low) / static_cast<double>(steps);
    std::size_t best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k <= steps; ++k) {
        const double value = misfit(log_low + static_cast<double>(k) * step);
        if (value < best_value) {
            best_value = value;
            best = k;
        }
    }
    const double centre = log_low + static_cast<double>(best) * step;
    double log_alpha = brentMinimum(misfit, centre - step, centre + step, 1e-10);

    double value = misfit(log_alpha);
    double curvature = 0.0;
    for (int iteration = 0; iteration < 20; ++iteration) {
        const auto [rj, jj] = misfit.normalEquations(log_alpha);
        curvature = jj;
        if (!(jj > 0.0)) {
            break;
        }
        const double delta = rj / jj;
        const double trial_value = misfit(log_alpha + delta);
        if (!(trial_value <= value)) {
            break;
        }
        log_alpha += delta;
        value = trial_value;
        if (std::abs(delta) < 1e-13) {
            break;
        }
    }

    GammaFit fit;
    fit.diffusivity = std::exp(log_alpha);
    fit.gamma = fit.diffusivity * solid.density * solid.heat_capacity / solid.conductivity;
    fit.points = misfit.size();
    fit.rms_residual = std::sqrt(value / static_cast<double>(fit.points));
    fit.sensitivity = std::sqrt(curvature / static_cast<double>(fit.points));
    if (fit.points > 1 && curvature > 0.0) {
        const double variance = value / static_cast<double>(fit.points - 1);
        fit.gamma_std_error = fit.gamma * std::sqrt(variance / curvature);
    }
    return fit;
}

} // namespace tdem
