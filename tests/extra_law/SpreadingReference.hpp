#pragma once
// The extra law's reference for the registry's typed tests (read by
// tests/validation/thermal/LawReferences.hpp in the registry's own build): the law's formula
// written a second time, as every law's is.

#include "laws/SpreadingLaw.hpp"

namespace tdem::test {

template <class Law>
struct TwoSphereReference;

template <>
struct TwoSphereReference<SpreadingLaw> {
    static constexpr double paper_radius_factor = 1.0; // Hertz, as Batchelor & O'Brien
    static double halfResistance(const SpreadingLaw& law, double kappa, double a) {
        return law.spreading_factor / (kappa * a);
    }
};

} // namespace tdem::test
