// The checkpoint reader (io/Checkpoint.hpp, readCheckpointHeader), which reads a file: each input
// is written to a file in memory first.
#include "Fuzzing.hpp"
#include "tdem/io/Checkpoint.hpp"

#include <cstring>
#include <filesystem>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace {

/// A file in memory (memfd) with a path: no scratch file is left on disk when libFuzzer ends
/// the process without running destructors.
class MemoryFile {
public:
    MemoryFile() : m_fd(::memfd_create("tdem-fuzz-checkpoint", 0)) {
        if (m_fd < 0) {
            std::perror("memfd_create");
            std::exit(2);
        }
        m_path = "/proc/self/fd/" + std::to_string(m_fd);
    }
    void write(std::string_view bytes) const {
        const auto size = static_cast<ssize_t>(bytes.size());
        if (::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, bytes.data(), bytes.size(), 0) != size) {
            std::perror("writing the memory file");
            std::exit(2);
        }
    }
    const std::filesystem::path& path() const noexcept { return m_path; }

private:
    int m_fd;
    std::filesystem::path m_path;
};

void readAsCheckpoint(std::string_view bytes) {
    static const MemoryFile file;
    file.write(bytes);
    try {
        tdem::readCheckpointHeader(file.path());
    } catch (const tdem::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = tdem::fuzz::asText(data, size);
    readAsCheckpoint(bytes);
    // The checksum stops almost every mutation before the payload is parsed. But a header that
    // promises more payload than the file holds makes the reader parse what is there, to say in
    // which section a truncated file ends: with the size field (bytes 12 to 19 of the fixed
    // header) at 2^64 - 1, every section and structure check runs on the mutated payload.
    constexpr std::size_t size_field = 12;
    if (size >= size_field + 8) {
        std::string unsized(bytes);
        std::memset(unsized.data() + size_field, 0xff, 8);
        readAsCheckpoint(unsized);
    }
    return 0;
}
