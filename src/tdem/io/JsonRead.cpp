// Reading JSON back (summary.json files of earlier stages and runs) with nlohmann/json, into the
// same tdem::Json the writers build, so that a value read and written again is the same text.
#include "tdem/core/Error.hpp"
#include "tdem/io/Json.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace tdem {
namespace {

Json fromNlohmann(const nlohmann::ordered_json& value) {
    using Type = nlohmann::ordered_json::value_t;
    switch (value.type()) {
    case Type::boolean:
        return Json(value.get<bool>());
    case Type::number_integer:
        return Json(value.get<std::int64_t>());
    case Type::number_unsigned: {
        const auto u = value.get<std::uint64_t>();
        if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
            return Json(static_cast<std::int64_t>(u));
        }
        return Json(static_cast<double>(u));
    }
    case Type::number_float:
        return Json(value.get<double>());
    case Type::string:
        return Json(value.get<std::string>());
    case Type::array: {
        Json array = Json::array();
        for (const auto& element : value) {
            array.push(fromNlohmann(element));
        }
        return array;
    }
    case Type::object: {
        Json object = Json::object();
        for (const auto& [key, member] : value.items()) {
            object[key] = fromNlohmann(member);
        }
        return object;
    }
    default:
        return Json();
    }
}

} // namespace

Json parseJson(std::string_view text, const std::string& source) {
    try {
        return fromNlohmann(nlohmann::ordered_json::parse(text.begin(), text.end()));
    } catch (const nlohmann::ordered_json::parse_error& e) {
        const std::size_t at = std::min(e.byte, text.size());
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
        throw Error(fmt::format("{}:{}: not valid JSON ({})", source, line, e.what()));
    }
}

Json readJsonFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(fmt::format("{}: cannot open the JSON file (does it exist?)", path.string()));
    }
    std::stringstream text;
    text << in.rdbuf();
    return parseJson(text.str(), path.string());
}

} // namespace tdem
