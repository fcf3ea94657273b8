#pragma once

#include "tdem/thermal/ContactRadius.hpp"

#include <array>
#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>

namespace tdem {

/// One named parameter of a conductance law, declared in the law's own header: everything the
/// case reader, the writer, `tdem check` and docs/case-file.md need, so that none of them names
/// a law or a parameter. The default is the member's initialiser (one place for it).
template <class Law>
struct LawParameter {
    std::string_view key;     ///< case-file key in [heat], e.g. "lambda"
    std::string_view unit;    ///< "-" when dimensionless
    std::string_view meaning; ///< one line for docs/case-file.md and `tdem check`
    double Law::*member;      ///< the field the key sets
    /// Whether a value is physical; a case file with any other value is refused.
    bool (*valid)(double value) noexcept;
    /// What `valid` accepts, completing "<key> must be ...", e.g. "< 0".
    std::string_view requirement;
};

namespace detail {
template <class List, class Law>
inline constexpr bool is_parameter_list = false;
template <class Law, std::size_t N>
inline constexpr bool is_parameter_list<std::array<LawParameter<Law>, N>, Law> = true;

/// Whether every parameter's default passes its own check: a law whose defaults it would refuse
/// from a case file is a mistake in its header.
template <class Law>
constexpr bool defaultsAreValid() {
    const Law defaults{};
    for (const LawParameter<Law>& p : Law::parameters) {
        if (!p.valid(defaults.*(p.member))) {
            return false;
        }
    }
    return true;
}
} // namespace detail

/// What a conductance law must provide (docs/models.md, "Conductance laws"): its case-file
/// name, a one-line description and the reference (for `tdem check` and docs/case-file.md), the
/// contact radius its paper derives it with (what a case without heat.contact_radius uses: a law
/// run with another radius is off by up to sqrt(2)), its parameters as a compile-time list of
/// LawParameter, and the half-resistance [K/W] of one body
/// of conductivity kappa [W/(m K)] at a contact of radius a [m]. A pair conducts
/// 1 / (r_i + r_j) and an isothermal wall contact 1 / r_i. The call is noexcept and const: laws
/// are stateless apart from their named parameters, so one object serves every contact of a
/// pass. Default-constructed, a law holds its default parameters.
template <class Law>
concept ConductanceLawType = std::copyable<Law> && std::default_initializable<Law> &&
    requires(const Law law, double kappa, double a) {
    { Law::key } -> std::convertible_to<std::string_view>;
    { Law::description } -> std::convertible_to<std::string_view>;
    { Law::reference } -> std::convertible_to<std::string_view>;
    { Law::default_contact_radius } -> std::convertible_to<ContactRadiusModel>;
    { law.halfResistance(kappa, a) }
    noexcept->std::same_as<double>;
} && detail::is_parameter_list<std::remove_cv_t<decltype(Law::parameters)>, Law> &&
    detail::defaultsAreValid<Law>();

} // namespace tdem
