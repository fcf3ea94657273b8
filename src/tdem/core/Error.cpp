#include "tdem/core/Error.hpp"

namespace tdem {

std::string Error::format(const ErrorContext& context, const std::string& message) {
    std::string out;
    if (!context.file.empty()) {
        out += context.file;
        if (context.line > 0) {
            out += ":" + std::to_string(context.line);
        }
        out += ": ";
    }
    if (!context.key.empty()) {
        out += "'" + context.key + "': ";
    }
    return out + message;
}

} // namespace tdem
