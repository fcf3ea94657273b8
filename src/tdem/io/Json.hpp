#pragma once

// A small JSON value for summary.json: null, booleans, numbers, strings, arrays and objects that
// keep their insertion order (so output is deterministic and reads like the code that built it).
// Doubles are written with 17 significant digits (exact; an integral double keeps a ".0" so it
// reads back as a float); NaN and infinities, which JSON cannot hold, as null.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace tdem {

class Json {
public:
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() = default; ///< null
    Json(std::nullptr_t) {}
    Json(bool value) : m_value(value) {}
    Json(double value) : m_value(value) {}
    Json(int value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(long value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(long long value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(unsigned value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(unsigned long value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(unsigned long long value) : m_value(static_cast<std::int64_t>(value)) {}
    Json(const char* value) : m_value(std::string(value)) {}
    Json(std::string_view value) : m_value(std::string(value)) {}
    Json(std::string value) : m_value(std::move(value)) {}
    Json(Array value) : m_value(std::move(value)) {}
    Json(Object value) : m_value(std::move(value)) {}

    static Json array() { return Json(Array{}); }
    static Json object() { return Json(Object{}); }
    /// An array of numbers.
    static Json numbers(const std::vector<double>& values);

    bool isNull() const noexcept { return std::holds_alternative<std::nullptr_t>(m_value); }
    bool isObject() const noexcept { return std::holds_alternative<Object>(m_value); }
    bool isArray() const noexcept { return std::holds_alternative<Array>(m_value); }

    /// The member `key` of an object, added (as null) if missing; a null value becomes an
    /// empty object first. Throws tdem::Error on other types.
    Json& operator[](std::string_view key);
    /// Appends to an array; a null value becomes an empty array first.
    void push(Json value);

    /// The text: `indent` spaces per level (0: one line), ending without a newline.
    std::string dump(int indent = 2) const;

private:
    void dumpTo(std::string& out, int indent, int depth) const;

    std::variant<std::nullptr_t, bool, std::int64_t, double, std::string, Array, Object> m_value{
        nullptr};
};

/// `text` as a JSON string literal, quotes included.
std::string jsonQuote(std::string_view text);

/// Writes value.dump() and a newline to `path`, atomically.
void writeJsonFile(const std::filesystem::path& path, const Json& value);

} // namespace tdem
