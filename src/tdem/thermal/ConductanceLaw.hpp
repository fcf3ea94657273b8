#pragma once

#include "tdem/core/Error.hpp"
#include "tdem/thermal/ConductanceLawConcept.hpp"
#include "tdem/thermal/laws/ArgentoBouvard.hpp"
#include "tdem/thermal/laws/BatchelorOBrien.hpp"
#include "tdem/thermal/laws/KianiJalali.hpp"
#include "tdem/thermal/laws/Ott.hpp"

#include <array>
#include <string>
#include <string_view>
#include <variant>

namespace tdem {

/// The registry of conductance laws: a closed variant. Adding a law is one header in laws/ and one
/// alternative here; names, parsing and dispatch follow from the list. The first alternative is
/// the default (SPEC: kiani-jalali).
using ConductanceLaw = std::variant<KianiJalali, BatchelorOBrien, ArgentoBouvard, Ott>;

namespace detail {
template <class Variant>
struct LawKeys;
template <class... Laws>
struct LawKeys<std::variant<Laws...>> {
    static_assert((ConductanceLawType<Laws> && ...), "every law must satisfy ConductanceLawType");
    static constexpr std::array<std::string_view, sizeof...(Laws)> keys{Laws::key...};
};
} // namespace detail

/// The case-file names of all laws, in registry order.
inline constexpr auto conductance_law_names = detail::LawKeys<ConductanceLaw>::keys;

/// The law called `name`, with its default parameters. Throws tdem::Error naming the valid
/// names otherwise; `context` says where the name came from (file, line, key).
ConductanceLaw parseConductanceLaw(std::string_view name, const ErrorContext& context = {});

/// The case-file name of the law held.
std::string_view conductanceLawName(const ConductanceLaw& law) noexcept;

} // namespace tdem
