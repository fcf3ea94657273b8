#pragma once

// What the fuzz targets share. A target catches tdem::Error, a reader's clean rejection of a bad
// file; anything else escapes and crashes the fuzzer (a finding), and so does an accepted input
// that breaks a promise the reader's header makes (finding()).

#include "tdem/core/Error.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/io/ParticleFile.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace tdem::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) noexcept {
    return {reinterpret_cast<const char*>(data), size};
}

/// Reports a broken promise on an accepted input and aborts, so that libFuzzer keeps the input.
[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "tdem fuzz finding: %s\n", what.c_str());
    std::abort();
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// ParticleFile.hpp: "a bed read back is bit-identical". `text` is `bed` as tdem writes it.
inline void checkReadsBack(const Particles& bed, const std::string& text, const char* format) {
    Particles back;
    try {
        back = parseParticleText(text, "written bed").particles;
    } catch (const Error& e) {
        finding(std::string("an accepted bed written as ") + format +
                " does not read back: " + e.what());
    }
    if (!sameBytes(back.id, bed.id) || !sameBytes(back.position, bed.position) ||
        !sameBytes(back.velocity, bed.velocity) ||
        !sameBytes(back.angular_velocity, bed.angular_velocity) ||
        !sameBytes(back.radius, bed.radius) || !sameBytes(back.temperature, bed.temperature)) {
        finding(std::string("an accepted bed written as ") + format + " reads back changed");
    }
}

/// Reads `text` as a particle file; an accepted bed must hold particles and survive being
/// written as CSV (state.csv) and as a dump and read again.
inline void fuzzParticleText(std::string_view text) {
    ParticleFileContents contents;
    try {
        contents = parseParticleText(text, "fuzz input");
    } catch (const Error&) {
        return;
    }
    if (contents.particles.empty()) {
        finding("accepted a bed without particles");
    }
    checkReadsBack(contents.particles, particlesToCsv(contents.particles), "CSV");
    checkReadsBack(contents.particles, particlesToDump(contents.particles), "a dump");
}

/// The input as a file of `format`: as it is if it already reads as one, else after `marker`,
/// the line that makes it one (so that a mutation that breaks the marker still tests the reader).
inline std::string asFormat(std::string_view text, ParticleFileFormat format,
                            std::string_view marker) {
    std::string out;
    if (detectParticleFileFormat(text) != format) {
        out.append(marker).append("\n");
    }
    return out.append(text);
}

} // namespace tdem::fuzz
