#pragma once

#include <cstdint>

namespace tdem {

/// Below this many items a thermal loop runs on one thread: forking a team costs microseconds,
/// more than a few thousand flux updates, and small networks (tests, chains) step many times.
/// Results do not depend on it: every loop writes each element from the same operations.
inline constexpr std::int64_t thermal_parallel_min_items = 1024;

} // namespace tdem
