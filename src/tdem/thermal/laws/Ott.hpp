#pragma once

#include "tdem/thermal/ConductanceLawConcept.hpp"

#include <array>
#include <numbers>
#include <string_view>

namespace tdem {

/// Ott's refit of the Argento-Bouvard resistance.
///
/// Equation (paper Eq. 35 with Ott's constant): r = beta / (pi kappa a), two equal spheres
/// conduct k = pi / (2 beta) kappa a. Ott repeated the finite-element fit with a finer model and
/// found beta = 0.952. The paper compares it with the Hertz radius a = sqrt(R* delta), the law's
/// default contact radius.
///
/// Reference: J. K. Ott, Modeling the microstructural and micromechanical influence on effective
/// properties of granular electrode structures, PhD thesis, Karlsruhe Institute of Technology
/// (2015) (no DOI known to us); used in O. Birkholz, Y. Gan, M. Kamlah, Powder Technol. 351 (2019)
/// 54-65.
///
/// Parameters:
///   beta [-]  fitting constant, 0.952 (> 0).
///
/// Validity: as Argento-Bouvard; solid conduction through elastically flattened contacts.
struct Ott {
    static constexpr std::string_view key = "ott";
    static constexpr std::string_view description =
        "Ott's refit of Argento-Bouvard, r = beta / (pi kappa a) (paper Eq. 35)";
    static constexpr std::string_view reference =
        "J. K. Ott, PhD thesis, Karlsruhe Institute of Technology (2015)";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;

    double beta = 0.952; ///< [-]

    static constexpr std::array parameters{
        LawParameter<Ott>{"beta", "-", "fitting constant of the resistance (Ott: 0.952)",
                          &Ott::beta, [](double v) noexcept { return v > 0.0; }, "> 0"}};

    double halfResistance(double conductivity, double contact_radius) const noexcept {
        return beta / (std::numbers::pi * conductivity * contact_radius);
    }
};

} // namespace tdem
