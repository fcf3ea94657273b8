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

    /// The member `key` of an object; nullptr if this is not an object or has no such member.
    const Json* find(std::string_view key) const noexcept;
    /// The value as a double: a number, or NaN for null (how NaN and infinities are written).
    /// Throws tdem::Error for other types.
    double number() const;
    /// The member `key` as a number (number()); NaN if it is missing.
    double number(std::string_view key) const;
    /// The elements of an array; throws tdem::Error for other types.
    const Array& elements() const;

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

/// Parses JSON text (with nlohmann/json); `source` names the text in errors. Integers stay
/// integers and object members keep their order, so parse(dump(x)).dump() == dump(x).
Json parseJson(std::string_view text, const std::string& source);

/// Reads and parses a JSON file; a missing or malformed file is a tdem::Error naming it.
Json readJsonFile(const std::filesystem::path& path);

} // namespace tdem
