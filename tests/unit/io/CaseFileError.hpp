#pragma once

// The case-file tests' one way to read what a bad case says.

#include "../ErrorMessage.hpp"
#include "tdem/io/CaseFile.hpp"

#include <string>

namespace tdem::test {

/// The error that reading `text` as the file "case.toml" gives, or "no error".
inline std::string caseFileError(const std::string& text) {
    return messageOf([&] { parseCaseString(text, "case.toml"); });
}

} // namespace tdem::test
