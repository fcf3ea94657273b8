#pragma once

#include "tdem/core/Error.hpp"

#include <array>
#include <string_view>

namespace tdem {

/// How the contact radius a follows from the overlap delta and the effective radius R*
/// (R* = R_i R_j / (R_i + R_j) for a pair, R_i for a wall); docs/models.md, "Contact radius":
///   geometric: a = sqrt(2 R* delta), the chord of the overlapping caps (the paper's
///              R_P dphi = sqrt(R_P delta) for equal spheres, Eq. 38; the sphere-plane cap);
///   hertz:     a = sqrt(R* delta) = (3 F_n R* / (4 E*))^(1/3), the static Hertz contact circle.
enum class ContactRadiusModel { geometric, hertz };

inline constexpr std::array<std::string_view, 2> contact_radius_names{"geometric", "hertz"};

/// a^2 / (R* delta) for the model: the radius is sqrt(factor R* delta), so the hot loop does not
/// branch on the model.
constexpr double contactRadiusFactor(ContactRadiusModel model) noexcept {
    return model == ContactRadiusModel::geometric ? 2.0 : 1.0;
}

/// The contact radius a = sqrt(factor R* delta) [m] (`sqrt_factor` = the root of
/// contactRadiusFactor()) from `contact_root` = sqrt(R* delta), the root the contact force takes
/// too: sqrt(factor) times it, equal to the direct root to an ulp or two. T a double or a lane
/// type (core/Simd.hpp).
template <class T>
inline T contactRadiusFromRoot(double sqrt_factor, const T& contact_root) noexcept {
    return T(sqrt_factor) * contact_root;
}

/// The model called `name` ("geometric" or "hertz"); throws tdem::Error listing both otherwise.
ContactRadiusModel parseContactRadiusModel(std::string_view name, const ErrorContext& context = {});

std::string_view contactRadiusModelName(ContactRadiusModel model) noexcept;

} // namespace tdem
