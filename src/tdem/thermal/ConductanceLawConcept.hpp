#pragma once

#include <concepts>
#include <string_view>

namespace tdem {

/// What a conductance law must provide: its case-file name and the half-resistance [K/W] of one
/// body of conductivity kappa [W/(m K)] at a contact of radius a [m]. A pair conducts
/// 1 / (r_i + r_j) and an isothermal wall contact 1 / r_i (docs/models.md, "Conductance laws").
/// The call is noexcept and const: laws are stateless apart from their named parameters, so one
/// object serves every contact of a pass.
template <class Law>
concept ConductanceLawType = std::copyable<Law> && requires(const Law law, double kappa, double a) {
    { Law::key } -> std::convertible_to<std::string_view>;
    { law.halfResistance(kappa, a) }
    noexcept->std::same_as<double>;
};

} // namespace tdem
