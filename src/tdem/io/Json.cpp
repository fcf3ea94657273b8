#include "tdem/io/Json.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"

#include <cmath>
#include <fmt/core.h>
#include <limits>

namespace tdem {

Json Json::numbers(const std::vector<double>& values) {
    Array array;
    array.reserve(values.size());
    for (const double v : values) {
        array.emplace_back(v);
    }
    return Json(std::move(array));
}

Json& Json::operator[](std::string_view key) {
    if (isNull()) {
        m_value = Object{};
    }
    auto* object = std::get_if<Object>(&m_value);
    if (object == nullptr) {
        throw Error(
            fmt::format("JSON: cannot set member '{}' of a value that is not an object", key));
    }
    for (auto& [name, value] : *object) {
        if (name == key) {
            return value;
        }
    }
    object->emplace_back(std::string(key), Json());
    return object->back().second;
}

void Json::push(Json value) {
    if (isNull()) {
        m_value = Array{};
    }
    auto* array = std::get_if<Array>(&m_value);
    if (array == nullptr) {
        throw Error("JSON: cannot append to a value that is not an array");
    }
    array->push_back(std::move(value));
}

const Json* Json::find(std::string_view key) const noexcept {
    const auto* object = std::get_if<Object>(&m_value);
    if (object == nullptr) {
        return nullptr;
    }
    for (const auto& [name, value] : *object) {
        if (name == key) {
            return &value;
        }
    }
    return nullptr;
}

double Json::number() const {
    if (const double* d = std::get_if<double>(&m_value)) {
        return *d;
    }
    if (const std::int64_t* i = std::get_if<std::int64_t>(&m_value)) {
        return static_cast<double>(*i);
    }
    if (isNull()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    throw Error("JSON: expected a number, got " + dump(0));
}

double Json::number(std::string_view key) const {
    const Json* member = find(key);
    return member ? member->number() : std::numeric_limits<double>::quiet_NaN();
}

const Json::Array& Json::elements() const {
    if (const Array* array = std::get_if<Array>(&m_value)) {
        return *array;
    }
    throw Error("JSON: expected an array, got " + dump(0));
}

std::string jsonQuote(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        default:
            // Other control characters must be escaped; UTF-8 bytes pass through unchanged.
            if (static_cast<unsigned char>(c) < 0x20) {
                out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
            } else {
                out += c;
            }
        }
    }
    return out + "\"";
}

void Json::dumpTo(std::string& out, int indent, int depth) const {
    const auto newline = [&](int level) {
        if (indent > 0) {
            out += '\n';
            out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(level), ' ');
        }
    };
    if (std::holds_alternative<std::nullptr_t>(m_value)) {
        out += "null";
    } else if (const bool* b = std::get_if<bool>(&m_value)) {
        out += *b ? "true" : "false";
    } else if (const std::int64_t* i = std::get_if<std::int64_t>(&m_value)) {
        out += fmt::format("{}", *i);
    } else if (const double* d = std::get_if<double>(&m_value)) {
        if (!std::isfinite(*d)) {
            out += "null";
        } else {
            // A double stays a float for readers that tell them apart (Python's json): 1.6e6
            // is written 1600000.0, not 1600000.
            const std::string text = fmt::format("{:.17g}", *d);
            out += text;
            if (text.find_first_of(".e") == std::string::npos) {
                out += ".0";
            }
        }
    } else if (const std::string* s = std::get_if<std::string>(&m_value)) {
        out += jsonQuote(*s);
    } else if (const Array* array = std::get_if<Array>(&m_value)) {
        out += '[';
        for (std::size_t k = 0; k < array->size(); ++k) {
            out += k ? "," : "";
            newline(depth + 1);
            (*array)[k].dumpTo(out, indent, depth + 1);
        }
        if (!array->empty()) {
            newline(depth);
        }
        out += ']';
    } else if (const Object* object = std::get_if<Object>(&m_value)) {
        out += '{';
        for (std::size_t k = 0; k < object->size(); ++k) {
            out += k ? "," : "";
            newline(depth + 1);
            out += jsonQuote((*object)[k].first);
            out += indent > 0 ? ": " : ":";
            (*object)[k].second.dumpTo(out, indent, depth + 1);
        }
        if (!object->empty()) {
            newline(depth);
        }
        out += '}';
    }
}

std::string Json::dump(int indent) const {
    std::string out;
    dumpTo(out, indent, 0);
    return out;
}

void writeJsonFile(const std::filesystem::path& path, const Json& value) {
    writeFileAtomic(path, value.dump() + "\n");
}

} // namespace tdem
