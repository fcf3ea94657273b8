#include "tdem/core/Error.hpp"

#include <fmt/core.h>

namespace tdem {

// Built with fmt rather than string concatenation: g++ 12 reports a false -Wrestrict on
// `":" + std::to_string(...)` at -O3 (GCC bug 105329).
std::string Error::format(const ErrorContext& context, const std::string& message) {
    std::string out;
    if (!context.file.empty()) {
        out = context.line > 0 ? fmt::format("{}:{}: ", context.file, context.line)
                               : fmt::format("{}: ", context.file);
    }
    if (!context.key.empty()) {
        out += fmt::format("'{}': ", context.key);
    }
    return out + message;
}

} // namespace tdem
