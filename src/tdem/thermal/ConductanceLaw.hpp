#pragma once

#include "tdem/core/Error.hpp"
#include "tdem/thermal/ConductanceLawConcept.hpp"
#include "tdem/thermal/laws/ArgentoBouvard.hpp"
#include "tdem/thermal/laws/BatchelorOBrien.hpp"
#include "tdem/thermal/laws/KianiJalali.hpp"
#include "tdem/thermal/laws/Ott.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

// A build may append laws to the registry without editing this file: the registry's own test
// compiles the sources that include it a second time with a header that declares its law and
// defines TDEM_EXTRA_CONDUCTANCE_LAWS (ARCHITECTURE.md, "How to add a conductance law"). The
// library defines neither.
#ifdef TDEM_EXTRA_CONDUCTANCE_LAW_HEADER
#include TDEM_EXTRA_CONDUCTANCE_LAW_HEADER
#endif
#ifndef TDEM_EXTRA_CONDUCTANCE_LAWS
#define TDEM_EXTRA_CONDUCTANCE_LAWS
#endif

namespace tdem {

/// The registry of conductance laws: a closed variant, and the only list of them. Adding a law is
/// one header in laws/ and one alternative here; the case file's names and parameter keys, the
/// writer, `tdem check`, the dispatch per pass and the registry's tests follow from the list. The
/// first alternative is the default (docs/models.md, "Conductance laws": kiani-jalali).
using ConductanceLaw =
    std::variant<KianiJalali, BatchelorOBrien, ArgentoBouvard, Ott TDEM_EXTRA_CONDUCTANCE_LAWS>;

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
std::string_view conductanceLawName( // NOLINT(bugprone-exception-escape): see the definition
    const ConductanceLaw& law) noexcept;

/// One parameter of the law held, with its value: a LawParameter without the law's type.
struct ConductanceParameter {
    std::string_view key;
    std::string_view unit;
    std::string_view meaning;
    std::string_view requirement; ///< completes "<key> must be ..."
    double value;
    bool (*valid)(double value) noexcept;
};

/// The law held, described by its header's declarations (parameters with their current values).
struct ConductanceLawInfo {
    std::string_view key;
    std::string_view description;
    std::string_view reference;
    ContactRadiusModel default_contact_radius;    ///< the radius its paper uses
    std::vector<ConductanceParameter> parameters; ///< in the header's order
};
ConductanceLawInfo conductanceLawInfo(const ConductanceLaw& law);

/// The contact radius model a run of `law` uses: `chosen` (a case's heat.contact_radius) when
/// there is one, else the radius the law's paper uses (its header's default_contact_radius), so
/// that no law runs sqrt(2) off its paper unless a case asks for it.
ContactRadiusModel contactRadiusModelFor( // NOLINT(bugprone-exception-escape): see the definition
    const ConductanceLaw& law, std::optional<ContactRadiusModel> chosen) noexcept;

/// The held law's parameter `key`, or nothing when the held law has no parameter of that name.
std::optional<ConductanceParameter> conductanceLawParameter(const ConductanceLaw& law,
                                                            std::string_view key);

/// Sets the held law's parameter `key` to `value` (unchecked: see ConductanceParameter::valid).
/// Returns false, changing nothing, when the held law has no parameter of that name.
bool setConductanceLawParameter( // NOLINT(bugprone-exception-escape): see the definition
    ConductanceLaw& law, std::string_view key, double value) noexcept;

/// Every parameter key of the registry, each once, in registry order (a key may belong to
/// several laws: beta).
std::vector<std::string_view> conductanceParameterKeys();

/// The names of the laws that have a parameter `key`, in registry order.
std::vector<std::string_view> lawsWithParameter(std::string_view key);

/// The law and its parameters for `tdem check`: lines laid out like describeCase's,
/// "name:" padded to 34 columns, then the value.
std::string describeConductanceLaw(const ConductanceLaw& law);

} // namespace tdem
