#include "tdem/thermal/ConductanceLaw.hpp"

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

} // namespace

ConductanceLaw parseConductanceLaw(std::string_view name, const ErrorContext& context) {
    ConductanceLaw law;
    if (!assignByName(name, law, std::make_index_sequence<std::variant_size_v<ConductanceLaw>>{})) {
        throw Error(context, fmt::format("unknown conductance law \"{}\"; valid names: {}", name,
                                         fmt::join(conductance_law_names, ", ")));
    }
    return law;
}

std::string_view conductanceLawName(const ConductanceLaw& law) noexcept {
    return std::visit([](const auto& l) -> std::string_view { return l.key; }, law);
}

} // namespace tdem
