#pragma once

#include "tdem/thermal/ConductanceLawConcept.hpp"

#include <array>
#include <string_view>

namespace tdem {

/// Kiani-Oshtorjani & Jalali pipe model, the tdem default.
///
/// Equation (paper Eqs. 17, 36, 37): the temperature drop inside a sphere between its centre and
/// a contact of radius a carrying heat flow Q is Q r with the half-resistance
///
///     r = -lambda / (2 kappa a),
///
/// where lambda = sum_m (2m+1)/(2m) P_m(cos psi) P_m(cos phi) is the converged Legendre series of
/// the paper's Eq. 13 (lambda < 0). The paper writes a = R_P dphi, the geometric cap radius
/// sqrt(2 R* delta) (= sqrt(R_P delta) for equal spheres, Eq. 38): the law's default contact
/// radius. Two equal spheres then conduct k = -kappa a / lambda
/// = 2.066 kappa a_Hertz (Eq. 40).
///
/// Reference: M. Kiani-Oshtorjani, P. Jalali, Thermal discrete element method for transient heat
/// conduction in granular packing under compressive forces, Int. J. Heat Mass Transfer 145 (2019)
/// 118753, doi:10.1016/j.ijheatmasstransfer.2019.118753.
///
/// Parameters:
///   lambda [-]  Legendre-series constant, computed in the paper as -0.6846 (must be < 0).
///
/// Validity: small contacts (a << R), the particle's interior at uniform conductivity, no
/// interstitial fluid, no radiation; contacts far enough apart on the sphere that the
/// series of Eq. 13 converges to the same constant for each of them.
struct KianiJalali {
    static constexpr std::string_view key = "kiani-jalali";
    static constexpr std::string_view description =
        "Kiani-Oshtorjani & Jalali pipe model, r = -lambda / (2 kappa a) (paper Eqs. 17, 36, 37)";
    static constexpr std::string_view reference = "Int. J. Heat Mass Transfer 145 (2019) 118753, "
                                                  "doi:10.1016/j.ijheatmasstransfer.2019.118753";
    static constexpr ContactRadiusModel default_contact_radius = ContactRadiusModel::geometric;

    double lambda = -0.6846; ///< [-]

    static constexpr std::array parameters{LawParameter<KianiJalali>{
        "lambda", "-", "Legendre-series constant of the pipe model (paper: -0.6846)",
        &KianiJalali::lambda, [](double v) noexcept { return v < 0.0; }, "< 0"}};

    double halfResistance(double conductivity, double contact_radius) const noexcept {
        return -lambda / (2.0 * conductivity * contact_radius);
    }
};

} // namespace tdem
