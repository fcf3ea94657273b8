#pragma once

#include <cstddef>
#include <span>

namespace tdem {

/// y = a p^b + c, the form the paper fits to gamma(p) and tau(p) (p in bar there).
struct PowerLawFit {
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
    double residual_sum_squares = 0.0; ///< sum (y - fit)^2
    double rms_residual = 0.0;         ///< sqrt(residual_sum_squares / n)
    int iterations = 0;                ///< Levenberg-Marquardt iterations
    bool converged = false;            ///< the step or the gradient became negligible

    double operator()(double p) const noexcept;
};

/// Least-squares fit of y = a p^b + c by Levenberg-Marquardt (analytic Jacobian, Marquardt's
/// diagonal scaling, the 3x3 damped normal equations solved directly). The start is found from the
/// data: for fixed b the model is linear in a and c, so a scan of b over [-3, 3] solving that 2x2
/// problem at each b gives the best (a, b, c) before any nonlinear step. Throws tdem::Error on
/// fewer than 3 points, mismatched sizes or a p <= 0.
PowerLawFit fitPowerLaw(std::span<const double> p, std::span<const double> y);

} // namespace tdem
