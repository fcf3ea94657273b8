#pragma once

// Files tdem writes are complete or absent (docs/models.md, "Output layout"): the text goes to
// `name.tmp-<pid>` in the same folder, is flushed to disk (fsync) and closed, and only then renamed
// over `name`. A killed run or a failed write therefore never leaves a half-written file, and an
// earlier file of the same name stays intact until the new one is whole.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace tdem {

/// Writes what `write` puts into the stream to `path`, atomically. Throws tdem::Error naming the
/// file when it cannot be written (e.g. the folder does not exist or is not writable); any
/// exception from `write` propagates. In both cases the temporary file is removed and an
/// existing `path` is untouched. The folder must exist.
void writeFileAtomic(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& write);

/// Writes `content` to `path`, atomically (as above).
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// The temporary name writeFileAtomic uses for `path` in this process.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

} // namespace tdem
