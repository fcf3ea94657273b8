// The checkpoint reader (io/Checkpoint.hpp, readCheckpointHeader), which reads a file: each input
// is written to a scratch file first.
#include "Fuzzing.hpp"
#include "tdem/io/Checkpoint.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

const std::filesystem::path& scratchFile() {
    static const std::filesystem::path path = [] {
        std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("tdem-fuzz-" + std::to_string(::getpid()) + ".tdemckpt");
        std::atexit([] { std::filesystem::remove(scratchFile()); });
        return file;
    }();
    return path;
}

void readAsCheckpoint(std::string_view bytes) {
    {
        std::ofstream out(scratchFile(), std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            std::fprintf(stderr, "cannot write the scratch file %s\n", scratchFile().c_str());
            std::exit(2);
        }
    }
    try {
        tdem::readCheckpointHeader(scratchFile());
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
