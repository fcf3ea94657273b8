#pragma once

namespace tdem {

/// The 1D conduction problem of the paper's Appendix A: a slab 0 <= x <= L (x up from the bottom
/// wall), T(0, t) = T_0, T(L, t) = T_L, T(x, 0) = T_init.
struct Slab1D {
    double length = 0.0;              ///< L [m]
    double bottom_temperature = 0.0;  ///< T_0 [K]
    double top_temperature = 0.0;     ///< T_L [K]
    double initial_temperature = 0.0; ///< T_init [K]
};

/// Which exact series evaluates the solution. Both are exact; they differ in how fast they
/// converge: the Fourier series (A5) like exp(-m^2 pi^2 Fo), the image (erfc) series like
/// erfc(n / sqrt(Fo)), Fo = alpha t / L^2. `automatic` takes images for Fo < 0.05 and Fourier
/// above, so that neither ever needs more than a dozen terms.
enum class SlabSeries { automatic, fourier, images };

/// C_m of Eq. (A6): 2/(m pi) [T_init (1 - (-1)^m) + (-1)^m T_L - T_0], m >= 1.
double slabFourierCoefficient(const Slab1D& slab, int m) noexcept;

/// Steady profile v(x) = T_0 + x/L (T_L - T_0).
double slabSteadyTemperature(const Slab1D& slab, double x) noexcept;

/// T(x, t) of Eq. (A5) for diffusivity alpha [m^2/s], summed until the remaining terms are below
/// 1e-14 of the temperature differences. At t = 0 it returns the initial condition (T_init inside,
/// the wall temperature at x = 0 and x = L) instead of summing the slowly converging series.
/// Throws tdem::Error for x outside [0, L], t < 0 or a non-positive L or alpha.
double slabTemperature(const Slab1D& slab, double diffusivity, double x, double t,
                       SlabSeries series = SlabSeries::automatic);

/// The characteristic time of Eq. (41) for the exact solution at height x, in closed form:
/// tau(x) = x (L - x) [a/2 + b (L + x)/6] / (alpha (a + b x)), a = T_init - T_0,
/// b = (T_0 - T_L)/L; at mid-height tau = L^2 / (8 alpha) whatever the temperatures. Throws
/// tdem::Error where T_init equals the steady temperature at x (tau is 0/0 there, e.g. at
/// mid-height of the paper's first case 500/300/400 K).
double slabCharacteristicTime(const Slab1D& slab, double diffusivity, double x);

} // namespace tdem
