#pragma once

// Case files (TOML, docs/case-file.md) to and from CaseConfig. Every problem is a tdem::Error whose
// message names the file, the line, the key path (e.g. `material.density`) and what was expected:
// unknown sections and keys, wrong types (an integer is accepted where a float is expected, not
// the reverse), non-finite numbers and non-physical values.

#include "tdem/config/CaseConfig.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

/// Reads and validates a case file. A relative `particles.file` is resolved against the case
/// file's folder, so a case and its bed can move together.
CaseConfig loadCaseFile(const std::filesystem::path& file);

/// Parses case-file text. `source_name` is used in error messages and as CaseConfig::source;
/// a relative `particles.file` is resolved against `base_dir`.
CaseConfig parseCaseString(std::string_view toml_text, const std::string& source_name = "<string>",
                           const std::filesystem::path& base_dir = {});

/// The built-in default case (`tdem` with no arguments): a small version of the study, identical
/// to cases/small.toml (a test keeps the two in step).
CaseConfig defaultCase();

/// The TOML text defaultCase() is parsed from.
std::string_view defaultCaseToml();

/// The resolved configuration as a complete case file (every key, defaults filled in; absent
/// optional keys as comments). Numbers are written in the shortest form that reads back
/// exactly, so parseCaseString(toToml(c)) reproduces c.
std::string toToml(const CaseConfig& config);

/// The case file's sections, in stage order ("material", "wall_material", ..., "output").
std::span<const std::string_view> caseFileSections() noexcept;

/// The keys of one section, in reading order (empty for an unknown section).
std::vector<std::string> caseFileKeys(std::string_view section);

/// Case-file names of the enumerations (the strings the TOML uses).
std::string_view toString(ContainerType type) noexcept;
std::string_view toString(ContactRadiusModel model) noexcept;
std::string_view toString(HeatSolverKind solver) noexcept;
std::string_view toString(ImplicitScheme scheme) noexcept;

} // namespace tdem
