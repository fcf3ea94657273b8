#include "tdem/thermal/ConductanceLaw.hpp"

#include <algorithm>
#include <cstddef>
#include <fmt/format.h>
#include <utility>

namespace tdem {

namespace {

template <std::size_t... I>
bool assignByName(std::string_view name, ConductanceLaw& law, std::index_sequence<I...>) {
    return ((std::variant_alternative_t<I, ConductanceLaw>::key == name ? (law.emplace<I>(), true)
                                                                        : false) ||
            ...);
}

/// Calls `f` with each law of the registry, default-constructed, in registry order.
template <class F, std::size_t... I>
void forEachDefaultLaw(F&& f, std::index_sequence<I...>) {
    (f(ConductanceLaw(std::in_place_index<I>)), ...);
}
template <class F>
void forEachDefaultLaw(F&& f) {
    forEachDefaultLaw(f, std::make_index_sequence<std::variant_size_v<ConductanceLaw>>{});
}

template <ConductanceLawType Law>
ConductanceLawInfo infoOf(const Law& law) {
    ConductanceLawInfo info{
        Law::key, Law::description, Law::reference, Law::default_contact_radius, {}};
    for (const LawParameter<Law>& p : Law::parameters) {
        info.parameters.push_back(
            {p.key, p.unit, p.meaning, p.requirement, law.*(p.member), p.valid});
    }
    return info;
}

std::string describeLine(std::string_view name, const std::string& value) {
    return fmt::format("{:<34} {}\n", fmt::format("{}:", name), value);
}

} // namespace

ConductanceLaw parseConductanceLaw(std::string_view name, const ErrorContext& context) {
    ConductanceLaw law;
    if (!assignByName(name, law, std::make_index_sequence<std::variant_size_v<ConductanceLaw>>{})) {
        throw Error(context, fmt::format("unknown conductance law \"{}\"; valid names: {}", name,
                                         fmt::join(conductance_law_names, ", ")));
    }
    return law;
}

// std::visit throws only on a valueless variant, which a variant of laws (plain structs of
// doubles) never becomes.
// NOLINTNEXTLINE(bugprone-exception-escape)
std::string_view conductanceLawName(const ConductanceLaw& law) noexcept {
    return std::visit([](const auto& l) -> std::string_view { return l.key; }, law);
}

// std::visit throws only on a valueless variant, which a variant of laws never becomes.
// NOLINTNEXTLINE(bugprone-exception-escape)
ContactRadiusModel contactRadiusModelFor(const ConductanceLaw& law,
                                         std::optional<ContactRadiusModel> chosen) noexcept {
    if (chosen) {
        return *chosen;
    }
    return std::visit([](const auto& l) { return l.default_contact_radius; }, law);
}

ConductanceLawInfo conductanceLawInfo(const ConductanceLaw& law) {
    return std::visit([](const auto& l) { return infoOf(l); }, law);
}

std::optional<ConductanceParameter> conductanceLawParameter(const ConductanceLaw& law,
                                                            std::string_view key) {
    for (const ConductanceParameter& p : conductanceLawInfo(law).parameters) {
        if (p.key == key) {
            return p;
        }
    }
    return std::nullopt;
}

// std::visit throws only on a valueless variant, which a variant of laws (plain structs of
// doubles) never becomes.
// NOLINTNEXTLINE(bugprone-exception-escape)
bool setConductanceLawParameter(ConductanceLaw& law, std::string_view key, double value) noexcept {
    return std::visit(
        [&]<ConductanceLawType Law>(Law& l) {
            for (const LawParameter<Law>& p : Law::parameters) {
                if (p.key == key) {
                    l.*(p.member) = value;
                    return true;
                }
            }
            return false;
        },
        law);
}

std::vector<std::string_view> conductanceParameterKeys() {
    std::vector<std::string_view> keys;
    forEachDefaultLaw([&](const ConductanceLaw& law) {
        for (const ConductanceParameter& p : conductanceLawInfo(law).parameters) {
            if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) {
                keys.push_back(p.key);
            }
        }
    });
    return keys;
}

std::vector<std::string_view> lawsWithParameter(std::string_view key) {
    std::vector<std::string_view> names;
    forEachDefaultLaw([&](const ConductanceLaw& law) {
        if (conductanceLawParameter(law, key)) {
            names.push_back(conductanceLawName(law));
        }
    });
    return names;
}

std::string describeConductanceLaw(const ConductanceLaw& law) {
    const ConductanceLawInfo info = conductanceLawInfo(law);
    std::string text =
        describeLine("conductance law", fmt::format("{}: {}", info.key, info.description));
    for (const ConductanceParameter& p : info.parameters) {
        text += describeLine(fmt::format("  {} [{}]", p.key, p.unit),
                             fmt::format("{} (must be {}): {}", p.value, p.requirement, p.meaning));
    }
    text += describeLine("  reference", std::string(info.reference));
    return text;
}

} // namespace tdem
