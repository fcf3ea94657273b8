#pragma once

#include "tdem/thermal/ConductanceLawConcept.hpp"

#include <array>
#include <string_view>

namespace tdem {

/// A law that exists only in the registry's own test: written as a header of
/// src/tdem/thermal/laws/ would be, to show that a header and one line make a law that the case
/// file, `tdem check`, the heat stage and the docs check all know.
///
/// Equation: a spreading half-resistance with an adjustable constant,
///
///     r = c / (kappa a),
///
/// Batchelor & O'Brien's at c = 1/4 (docs/models.md, "Conductance laws"); two equal spheres
/// conduct k = kappa a / (2 c).
///
/// Reference: none (a test law).
///
/// Parameters:
///   spreading_factor [-]  the constant c, 0.3 (> 0).
///
/// Contact radius: Hertz, a = sqrt(R* delta), as Batchelor & O'Brien's (the law's default).
///
/// Validity: that of Batchelor & O'Brien (a << R, solid conduction only).
struct SpreadingLaw {
    static constexpr std::string_view key = "test-spreading";
    static constexpr std::string_view description =
        "test law: spreading resistance r = c / (kappa a)";
    static constexpr std::string_view reference = "none (tests/extra_law)";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::hertz;

    double spreading_factor = 0.3; ///< [-]

    static constexpr std::array parameters{LawParameter<SpreadingLaw>{
        "spreading_factor", "-", "the constant c of r = c / (kappa a)",
        &SpreadingLaw::spreading_factor, [](double v) noexcept { return v > 0.0; }, "> 0"}};

    double halfResistance(double conductivity, double contact_radius) const noexcept {
        return spreading_factor / (conductivity * contact_radius);
    }
};

} // namespace tdem
