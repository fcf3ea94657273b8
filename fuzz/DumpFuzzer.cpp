// The LIGGGHTS/LAMMPS text dump reader (io/ParticleFile.hpp).
#include "Fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    tdem::fuzz::fuzzParticleText(tdem::fuzz::asFormat(
        tdem::fuzz::asText(data, size), tdem::ParticleFileFormat::LammpsDump, "ITEM: TIMESTEP"));
    return 0;
}
