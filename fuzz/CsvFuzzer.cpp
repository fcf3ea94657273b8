// The CSV bed reader (io/ParticleFile.hpp). Inputs that read as a dump or a Yade file belong to
// the other particle targets and are skipped.
#include "Fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = tdem::fuzz::asText(data, size);
    if (tdem::detectParticleFileFormat(text) == tdem::ParticleFileFormat::Csv) {
        tdem::fuzz::fuzzParticleText(text);
    }
    return 0;
}
