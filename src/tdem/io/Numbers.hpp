#pragma once

// Number <-> text for every text file tdem writes or reads. Written numbers round-trip exactly
// (docs/models.md, "Output layout": contact overlaps of 1e-8 m on positions of 1e-1 m need all 17
// digits).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

/// 17 significant digits ("{:.17g}"): exact, fixed width, for data files (CSV, dumps, VTK, JSON).
std::string formatExact(double value);

/// The shortest text that reads back as exactly `value` (for files people read, e.g. TOML).
std::string formatShortest(double value);

/// Parses the whole of `text` (surrounding blanks allowed, a leading '+' allowed) as a double,
/// correctly rounded; nullopt if it is not a number. "nan" and "inf" parse: callers that need
/// finite values check.
std::optional<double> parseDouble(std::string_view text) noexcept;

/// Parses the whole of `text` (surrounding blanks allowed) as a signed decimal integer.
std::optional<long long> parseInteger(std::string_view text) noexcept;

/// `text` without leading and trailing blanks (spaces, tabs, CR).
std::string_view trimBlanks(std::string_view text) noexcept;

/// The words of `text` between runs of blanks (spaces, tabs, CR), as views into it.
std::vector<std::string_view> splitBlanks(std::string_view text);

} // namespace tdem
