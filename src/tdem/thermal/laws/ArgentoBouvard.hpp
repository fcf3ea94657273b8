#pragma once

#include "tdem/thermal/ConductanceLawConcept.hpp"

#include <array>
#include <numbers>
#include <string_view>

namespace tdem {

/// Argento & Bouvard FEM-fitted contact resistance.
///
/// Equation (paper Eq. 35): the half-resistance of one sphere at a contact of radius a,
///
///     r = beta / (pi kappa a),
///
/// fitted to finite-element conduction through a sphere with flattened contacts; two equal
/// spheres conduct k = pi / (2 beta) kappa a. The paper uses the Hertz radius a = sqrt(R* delta),
/// the law's default contact radius.
///
/// Reference: C. Argento, D. Bouvard, Modeling the effective thermal conductivity of random
/// packing of spheres through densification, Int. J. Heat Mass Transfer 39 (1996) 1343-1350,
/// doi:10.1016/0017-9310(95)00210-3.
///
/// Parameters:
///   beta [-]  fitting constant, 0.899 (Argento & Bouvard's value; > 0).
///
/// Validity: the densities of their FEM study (contact radius up to a few tenths of R), solid
/// conduction only.
struct ArgentoBouvard {
    static constexpr std::string_view key = "argento-bouvard";
    static constexpr std::string_view description =
        "Argento & Bouvard FEM fit, r = beta / (pi kappa a) (paper Eq. 35)";
    static constexpr std::string_view reference =
        "Int. J. Heat Mass Transfer 39 (1996) 1343-1350, doi:10.1016/0017-9310(95)00210-3";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;

    double beta = 0.899; ///< [-]

    static constexpr std::array parameters{LawParameter<ArgentoBouvard>{
        "beta", "-", "fitting constant of the resistance (Argento & Bouvard: 0.899)",
        &ArgentoBouvard::beta, [](double v) noexcept { return v > 0.0; }, "> 0"}};

    double halfResistance(double conductivity, double contact_radius) const noexcept {
        return beta / (std::numbers::pi * conductivity * contact_radius);
    }
};

} // namespace tdem
