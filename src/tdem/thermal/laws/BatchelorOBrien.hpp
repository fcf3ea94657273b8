#pragma once

#include "tdem/thermal/ConductanceLawConcept.hpp"

#include <array>
#include <string_view>

namespace tdem {

/// Batchelor & O'Brien (BOB) conduction through a small circular contact.
///
/// Equation (paper Eq. 34): a sphere of conductivity kappa touching another through a flat
/// circle of radius a, heat entering through the circle into a half-space, has the spreading
/// half-resistance
///
///     r = 1 / (4 kappa a),
///
/// so two equal spheres conduct k = 2 kappa a. The paper uses the static Hertz radius
/// a = (3 F_n (1 - sigma^2) R_P / (4 E))^(1/3) = sqrt(R* delta), the law's default
/// contact radius.
///
/// Reference: G. K. Batchelor, R. W. O'Brien, Thermal or electrical conduction through a granular
/// material, Proc. R. Soc. Lond. A 355 (1977) 313-333, doi:10.1098/rspa.1977.0100. The same
/// formula is in Carslaw & Jaeger (1959) and Yovanovich (1967), as the paper notes.
///
/// Parameters: none.
///
/// Validity: a << R (the half-space limit; Argento & Bouvard show it over-predicts at large
/// deformation), solid conduction only (no gas gap), static elastic contact.
struct BatchelorOBrien {
    static constexpr std::string_view key = "batchelor-obrien";
    static constexpr std::string_view description =
        "Batchelor & O'Brien spreading through a small circle, r = 1 / (4 kappa a) (paper Eq. 34)";
    static constexpr std::string_view reference =
        "Proc. R. Soc. Lond. A 355 (1977) 313-333, doi:10.1098/rspa.1977.0100";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;

    static constexpr std::array<LawParameter<BatchelorOBrien>, 0> parameters{};

    double halfResistance(double conductivity, double contact_radius) const noexcept {
        return 1.0 / (4.0 * conductivity * contact_radius);
    }
};

} // namespace tdem
