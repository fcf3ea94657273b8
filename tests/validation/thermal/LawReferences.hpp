#pragma once
// The half-resistance of every law in the registry written a second time, from docs/models.md
// ("Conductance laws") rather than from the law headers, so that the validation tests do not take
// their reference values from the code under test. A law added to the registry without its
// reference here does not compile the validation suite.

#include "tdem/thermal/laws/ArgentoBouvard.hpp"
#include "tdem/thermal/laws/BatchelorOBrien.hpp"
#include "tdem/thermal/laws/KianiJalali.hpp"
#include "tdem/thermal/laws/Ott.hpp"

#include <numbers>

namespace tdem::test {

template <class Law>
inline constexpr bool no_reference_written = false;

/// halfResistance(law, kappa, a) [K/W] with the law's parameters, and paper_radius_factor: the
/// contact radius its paper derives it with, a = sqrt(f R* delta) (docs/models.md, "Contact
/// radius"); one specialisation per law.
template <class Law>
struct TwoSphereReference {
    static_assert(no_reference_written<Law>,
                  "write the law's half-resistance in tests/validation/thermal/LawReferences.hpp");
};

template <>
struct TwoSphereReference<KianiJalali> {
    static constexpr double paper_radius_factor = 2.0; // a = R_P dphi = sqrt(R_P delta), Eq. 38
    static double halfResistance(const KianiJalali& law, double kappa, double a) {
        return -law.lambda / (2.0 * kappa * a);
    }
};

template <>
struct TwoSphereReference<BatchelorOBrien> {
    static constexpr double paper_radius_factor = 1.0; // the static Hertz circle (paper Eq. 34)
    static double halfResistance(const BatchelorOBrien&, double kappa, double a) {
        return 1.0 / (4.0 * kappa * a);
    }
};

template <>
struct TwoSphereReference<ArgentoBouvard> {
    static constexpr double paper_radius_factor = 1.0; // Hertz, as the paper uses it (Eq. 35)
    static double halfResistance(const ArgentoBouvard& law, double kappa, double a) {
        return law.beta / (std::numbers::pi * kappa * a);
    }
};

template <>
struct TwoSphereReference<Ott> {
    static constexpr double paper_radius_factor = 1.0; // Hertz, as the paper uses it (Eq. 35)
    static double halfResistance(const Ott& law, double kappa, double a) {
        return law.beta / (std::numbers::pi * kappa * a);
    }
};

} // namespace tdem::test

// The registry's own test adds a law only in its build, and its reference with it
// (tests/CMakeLists.txt).
#ifdef TDEM_EXTRA_LAW_REFERENCE_HEADER
#include TDEM_EXTRA_LAW_REFERENCE_HEADER
#endif
