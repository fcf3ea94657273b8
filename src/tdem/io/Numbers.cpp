#include "tdem/io/Numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <system_error>

namespace tdem {

std::string formatExact(double value) {
    return fmt::format("{:.17g}", value);
}

std::string formatShortest(double value) {
    if (!std::isfinite(value)) {
        return fmt::format("{}", value);
    }
    // fmt's "{}" is the shortest round-trip form but writes 5e10 as "50000000000"; for long
    // fixed forms the shortest "%g" precision that reads back is easier to read.
    std::string text = fmt::format("{}", value);
    if (text.find('e') == std::string::npos && text.size() > 9) {
        for (int precision = 1; precision <= 17; ++precision) {
            std::string candidate = fmt::format("{:.{}g}", value, precision);
            if (parseDouble(candidate) == value) {
                text = candidate;
                break;
            }
        }
    }
    return text;
}

std::string_view trimBlanks(std::string_view text) noexcept {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!text.empty() && blank(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && blank(text.back())) {
        text.remove_suffix(1);
    }
    return text;
}

std::vector<std::string_view> splitBlanks(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t k = 0;
    while (k < text.size()) {
        const std::size_t start = text.find_first_not_of(" \t\r", k);
        if (start == std::string_view::npos) {
            break;
        }
        const std::size_t end = std::min(text.find_first_of(" \t\r", start), text.size());
        words.push_back(text.substr(start, end - start));
        k = end;
    }
    return words;
}

namespace {

/// `text` without blanks and one leading '+', or empty if a sign follows that '+' ("+-1").
std::string_view withoutPlus(std::string_view text) noexcept {
    text = trimBlanks(text);
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && (text.front() == '-' || text.front() == '+')) {
            return {};
        }
    }
    return text;
}

} // namespace

std::optional<double> parseDouble(std::string_view text) noexcept {
    text = withoutPlus(text);
    if (text.empty()) {
        return std::nullopt;
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

std::optional<long long> parseInteger(std::string_view text) noexcept {
    text = withoutPlus(text);
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

} // namespace tdem
