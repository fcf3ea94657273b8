#include "tdem/analysis/SlabSolution.hpp"

#include "tdem/core/Error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace tdem {
namespace {

using std::numbers::pi;
// Below this Fourier number the image series needs fewer terms than the Fourier series; at it both
// need about ten (exp(-m^2 pi^2 0.05) and erfc(n / sqrt(0.05)) reach 1e-16 by m = 9, n = 2).
constexpr double image_series_below_fourier_number = 0.05;

// Sum of (A5)'s series at xi = x/L, Fo = alpha t / L^2. Terms are bounded by
// 2 scale / (m pi) exp(-m^2 pi^2 Fo); once that bound is below `tolerance` and the ratio of
// successive bounds below 1/2, the rest sums to less than the bound.
double fourierSeries(const Slab1D& slab, double xi, double fourier, double scale,
                     double tolerance) {
    double sum = 0.0;
    for (int m = 1;; ++m) {
        const double md = static_cast<double>(m);
        const double decay = std::exp(-md * md * pi * pi * fourier);
        sum += slabFourierCoefficient(slab, m) * decay * std::sin(md * pi * xi);
        const double bound = 2.0 * scale / (md * pi) * decay;
        const double ratio = std::exp(-(2.0 * md + 1.0) * pi * pi * fourier);
        if (bound < tolerance && ratio < 0.5) {
            return sum;
        }
    }
}

// Response at xi to a unit step of the wall at xi = 0, the wall at xi = 1 held at zero, by the
// method of images: sum_n erfc((2n + xi) / (2 sqrt Fo)) - erfc((2n + 2 - xi) / (2 sqrt Fo)).
double unitStepImages(double xi, double fourier) {
    const double scale = 0.5 / std::sqrt(fourier);
    double sum = 0.0;
    for (int n = 0;; ++n) {
        const double near = std::erfc((2.0 * n + xi) * scale);
        sum += near - std::erfc((2.0 * n + 2.0 - xi) * scale);
        if (near < 1e-17) {
            return sum;
        }
    }
}

void checkSlab(const Slab1D& slab, double diffusivity) {
    if (!(slab.length > 0.0) || !(diffusivity > 0.0)) {
        throw Error("slab solution needs length > 0 and diffusivity > 0 (got L = " +
                    std::to_string(slab.length) + " m, alpha = " + std::to_string(diffusivity) +
                    " m^2/s)");
    }
}

} // namespace

double slabFourierCoefficient(const Slab1D& slab, int m) noexcept {
    const double sign = m % 2 == 0 ? 1.0 : -1.0;
    return 2.0 / (m * pi) *
           (slab.initial_temperature * (1.0 - sign) + sign * slab.top_temperature -
            slab.bottom_temperature);
}

double slabSteadyTemperature(const Slab1D& slab, double x) noexcept {
    return slab.bottom_temperature +
           x / slab.length * (slab.top_temperature - slab.bottom_temperature);
}

double slabTemperature(const Slab1D& slab, double diffusivity, double x, double t,
                       SlabSeries series) {
    checkSlab(slab, diffusivity);
    if (!(x >= 0.0 && x <= slab.length) || !(t >= 0.0)) {
        throw Error("slab solution asked at x = " + std::to_string(x) +
                    " m, t = " + std::to_string(t) +
                    " s, outside 0 <= x <= L = " + std::to_string(slab.length) + " m, t >= 0");
    }
    if (x == 0.0) {
        return slab.bottom_temperature;
    }
    if (x == slab.length) {
        return slab.top_temperature;
    }
    if (t == 0.0) {
        return slab.initial_temperature;
    }
    const double xi = x / slab.length;
    const double fourier = diffusivity * t / (slab.length * slab.length);
    const bool images =
        series == SlabSeries::images ||
        (series == SlabSeries::automatic && fourier < image_series_below_fourier_number);
    if (images) {
        return slab.initial_temperature +
               (slab.bottom_temperature - slab.initial_temperature) * unitStepImages(xi, fourier) +
               (slab.top_temperature - slab.initial_temperature) *
                   unitStepImages(1.0 - xi, fourier);
    }
    const double scale = 2.0 * std::abs(slab.initial_temperature - slab.bottom_temperature) +
                         std::abs(slab.top_temperature - slab.bottom_temperature);
    const double steady = slabSteadyTemperature(slab, x);
    if (scale == 0.0) {
        return steady;
    }
    return steady + fourierSeries(slab, xi, fourier, scale, 1e-14 * scale);
}

double slabCharacteristicTime(const Slab1D& slab, double diffusivity, double x) {
    checkSlab(slab, diffusivity);
    const double length = slab.length;
    const double a = slab.initial_temperature - slab.bottom_temperature;
    const double b = (slab.bottom_temperature - slab.top_temperature) / length;
    const double initial_offset = a + b * x; // T_init - T_steady(x)
    const double range = std::abs(a) + std::abs(b * length);
    if (!(x > 0.0 && x < length) || !(std::abs(initial_offset) > 1e-12 * range)) {
        throw Error("characteristic time undefined at x = " + std::to_string(x) +
                    " m: it needs 0 < x < L and T_init != T_steady(x)");
    }
    // Integrating (A3) over all time: alpha W'' = -(T_init - v(x)), W(0) = W(L) = 0, with
    // W = int_0^inf w dt = -int_0^inf (T_steady - T) dt.
    return x * (length - x) * (0.5 * a + b * (length + x) / 6.0) / (diffusivity * initial_offset);
}

} // namespace tdem
