#pragma once
// What every law in the registry must pass, written once over the law's type: the typed test
// LawRegistryTest.cpp runs it for each alternative of ConductanceLaw, in the suite and in the
// registry's own build with an extra law (tests/CMakeLists.txt).

#include "tdem/thermal/ConductanceLaw.hpp"

#include <fmt/format.h>
#include <optional>
#include <string>
#include <vector>

namespace tdem::test {

/// A value other than `p`'s default that its check accepts (so that reading it is seen), if any
/// of a few simple candidates is.
inline std::optional<double> otherValidValue(const ConductanceParameter& p) {
    for (const double v : {1.25 * p.value, 0.75 * p.value, p.value + 1.0, p.value - 1.0}) {
        if (v != p.value && p.valid(v)) {
            return v;
        }
    }
    return std::nullopt;
}

/// A value `p`'s check refuses, if any of a few simple candidates is.
inline std::optional<double> invalidValue(const ConductanceParameter& p) {
    for (const double v : {0.0, -p.value, -1.0, 1.0, -1e30, 1e30}) {
        if (!p.valid(v)) {
            return v;
        }
    }
    return std::nullopt;
}

/// `law` with each parameter moved to another valid value.
inline ConductanceLaw withOtherParameters(ConductanceLaw law) {
    for (const ConductanceParameter& p : conductanceLawInfo(law).parameters) {
        if (const std::optional<double> v = otherValidValue(p)) {
            setConductanceLawParameter(law, p.key, *v);
        }
    }
    return law;
}

/// The [heat] lines that select `law` with its parameters, as a user writes them.
inline std::string heatSectionFor(const ConductanceLaw& law) {
    const ConductanceLawInfo info = conductanceLawInfo(law);
    std::string text = fmt::format("[heat]\nmodel = \"{}\"\n", info.key);
    for (const ConductanceParameter& p : info.parameters) {
        text += fmt::format("{} = {:.17g}\n", p.key, p.value);
    }
    return text;
}

/// What docs/case-file.md's tables of laws (under headings "### Conductance laws...") lack for
/// `law`: a row | `"key"` | ... per law, its first naming the law's default (contact radius
/// `"hertz"`), and per parameter a row | `"key"` | `parameter` | default | unit |. Empty when it is
/// all there.
inline std::vector<std::string> missingFromDocs(const std::string& docs,
                                                const ConductanceLaw& law) {
    std::vector<std::string> missing;
    std::string table;
    for (std::size_t start = docs.find("\n### Conductance laws"); start != std::string::npos;
         start = docs.find("\n### Conductance laws", start + 1)) {
        table += docs.substr(start, docs.find("\n### ", start + 1) - start);
    }
    if (table.empty()) {
        return {"the heading '### Conductance laws'"};
    }
    const ConductanceLawInfo info = conductanceLawInfo(law);
    const std::string row = fmt::format("\n| `\"{}\"` | ", info.key);
    if (const std::size_t at = table.find(row); at == std::string::npos) {
        missing.push_back(fmt::format("a row for model \"{}\"", info.key));
    } else {
        const std::string radius = fmt::format("contact radius `\"{}\"`",
                                               contactRadiusModelName(info.default_contact_radius));
        if (table.substr(at + 1, table.find('\n', at + 1) - at - 1).find(radius) ==
            std::string::npos) {
            missing.push_back(fmt::format("'{}' in the first row of \"{}\"", radius, info.key));
        }
    }
    for (const ConductanceParameter& p : info.parameters) {
        const std::string parameter_row =
            fmt::format("{}`{}` | {} | {} |", row, p.key, p.value, p.unit);
        if (table.find(parameter_row) == std::string::npos) {
            missing.push_back(fmt::format("the row '{}'", parameter_row.substr(1)));
        }
    }
    return missing;
}

} // namespace tdem::test
