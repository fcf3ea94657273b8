#pragma once

#include "tdem/analysis/SlabSolution.hpp"
#include "tdem/core/Material.hpp"

#include <cstddef>
#include <span>

namespace tdem {

/// alpha = gamma kappa_P / (rho c_p) with the solid's rho, c_p, kappa_P (the paper's definition).
double diffusivityFromGamma(double gamma, const Material& solid) noexcept;

// kappa_eff = Q L / (A dT) is effectiveConductivity() in solver/HeatSteady.hpp.

/// The gamma that the steady network predicts: the bed stores heat only in its solid, so its
/// diffusivity is kappa_eff / (phi rho c_p) and gamma = kappa_eff / (phi kappa_P).
double expectedGamma(double effective_conductivity, double solid_fraction,
                     double particle_conductivity) noexcept;

struct GammaFit {
    double gamma = 0.0;
    double diffusivity = 0.0;     ///< alpha of the fit [m^2/s]
    double rms_residual = 0.0;    ///< sqrt(mean (T_data - T_analytic)^2) [K]
    double gamma_std_error = 0.0; ///< linearised standard error of gamma (0 with one point)
    std::size_t points = 0;       ///< data points used (NaN entries skipped)
    /// RMS of dT/d(ln gamma) over the points [K]: how much the analytic profiles move when gamma
    /// changes by a factor e. Near zero (all profiles untouched or already steady) the data do
    /// not determine gamma and the fit is arbitrary.
    double sensitivity = 0.0;
};

/// Least-squares gamma between binned temperatures and Eq. (A5). `temperatures` is row-major
/// [time][height]: temperatures[k * heights.size() + b] at times[k] and height heights[b] above
/// the bottom wall (0 <= heights[b] <= L). NaN entries (empty bins) are skipped.
///
/// The solution depends on alpha only through alpha t, so the search runs on ln alpha: a scan over
/// Fourier numbers 1e-6 ... 1e3 of the sampled times brackets the global minimum, Brent's method
/// refines it, and Gauss-Newton (numerical derivative in ln alpha) polishes it. Throws tdem::Error
/// on mismatched sizes, no usable point or no point with t > 0 inside the slab.
GammaFit fitGamma(const Slab1D& slab, const Material& solid, std::span<const double> times,
                  std::span<const double> heights, std::span<const double> temperatures);

} // namespace tdem
