#pragma once

#include <stdexcept>
#include <string>

namespace tdem {

/// Where a bad value came from: a file, a line in it and a key path (any may be empty).
struct ErrorContext {
    std::string file;
    int line = 0;
    std::string key;
};

/// The project's one exception type. `what()` is a complete message for the user: the context
/// (file:line: key) first, then what is wrong and, where known, what to do.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    Error(const ErrorContext& context, const std::string& message)
        : std::runtime_error(format(context, message)), m_context(context) {}

    const ErrorContext& context() const noexcept { return m_context; }

private:
    static std::string format(const ErrorContext& context, const std::string& message);
    ErrorContext m_context;
};

} // namespace tdem
