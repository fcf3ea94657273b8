// The LAMMPS/LIGGGHTS data file reader (io/LammpsData.hpp).
#include "Fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    tdem::fuzz::fuzzParticleText(tdem::fuzz::asFormat(
        tdem::fuzz::asText(data, size), tdem::ParticleFileFormat::LammpsData, "title\n1 atoms"));
    return 0;
}
