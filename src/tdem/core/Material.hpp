#pragma once

#include <numbers>

namespace tdem {

/// A solid's properties, SI units (docs/models.md, "Particles and materials"). Defaults are the
/// paper's Table 1 glass-like particles.
struct Material {
    double density = 2500.0;        ///< rho [kg/m^3]
    double youngs_modulus = 5.0e10; ///< E [Pa]
    double poisson_ratio = 0.2;     ///< sigma [-]
    double restitution = 0.865;     ///< e, normal coefficient of restitution [-], (0, 1]
    double friction = 0.3;          ///< mu, Coulomb sliding friction [-]
    double conductivity = 205.0;    ///< kappa [W/(m K)]
    double heat_capacity = 900.0;   ///< c_p, specific heat [J/(kg K)]
    /// Total hemispherical emissivity [-], in [0, 1]: 0 (the default) radiates nothing
    /// (thermal/Radiation.hpp).
    double emissivity = 0.0;

    double shearModulus() const noexcept { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// 4/3 pi R^3, for R a double or a lane type (core/Simd.hpp): the pair loops take the masses
/// from the radii through this one formula.
template <class T>
inline T sphereVolume(const T& radius) noexcept {
    return T(4.0 / 3.0 * std::numbers::pi) * radius * radius * radius;
}

/// Rayleigh time t_R = pi R sqrt(rho/G) / (0.1631 sigma + 0.8766): the period of the Rayleigh
/// surface wave across a particle, the usual upper bound scale for a stable DEM time step.
double rayleighTime(const Material& material, double radius) noexcept;

} // namespace tdem
