#pragma once

#include <filesystem>
#include <string_view>

namespace tdem {

/// A file tdem ships (the plot script, the cases): an installed tdem's copy
/// (<prefix>/share/tdem/`installed` for <prefix>/bin/tdem, the path between the two fixed at
/// configure time), else the source tree's `in_source` (a binary in its build tree). Empty when
/// neither exists.
std::filesystem::path dataFile(std::string_view installed, std::string_view in_source);

} // namespace tdem
