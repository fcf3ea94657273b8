#pragma once

// Helpers for tests that check what an error says.

#include "tdem/core/Error.hpp"

#include <functional>
#include <gtest/gtest.h>
#include <string>

namespace tdem::test {

/// The message of the tdem::Error that `f` throws, or "no error".
inline std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

inline void expectContains(const std::string& message, const std::string& part) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

} // namespace tdem::test
