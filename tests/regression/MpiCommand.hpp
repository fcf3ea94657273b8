#pragma once

// What the tests that run the binary under mpirun share: the command line, and the head of a
// case on the pressed 800-sphere bed (tests/data/pressed-bed-800.csv, copied in as bed.csv).

#include <string>

namespace tdem::test {

/// The command line of `tdem ARGUMENTS` on `ranks` ranks under mpirun (0: plain tdem), with Open
/// MPI's variables for root and more ranks than cores.
inline std::string tdemOnRanks(int ranks, const std::string& arguments) {
    std::string command = "'" TDEM_BINARY "' " + arguments;
#ifdef TDEM_MPIEXEC
    if (ranks > 0) {
        command = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                  "OMPI_MCA_mpi_yield_when_idle=1 '" TDEM_MPIEXEC "' -np " +
                  std::to_string(ranks) + " --oversubscribe " + command;
    }
#endif
    return command;
}

/// The material, container and bed of the pressed 800-sphere bed, with the plate where the
/// serial compression to 10 kPa left it: a heat-stage case adds its [heat] and [output].
constexpr const char* kPressedBedCase = R"([material]
youngs_modulus = 5.0e8
[container]
radius = 0.015
height = 0.2
plate_z = 0.070408339326219482
[particles]
file = "bed.csv"
)";

/// kPressedBedCase heated 20 s in implicit steps of 0.5 s, profiles at 5 s and 20 s, into out/;
/// the [output] section last, for a test to add keys to.
inline std::string pressedBedHeatCase() {
    return std::string(kPressedBedCase) + R"([heat]
solver = "implicit"
duration = 20.0
dt = 0.5
profile_times = [5.0, 20.0]
[output]
dir = "out"
)";
}

} // namespace tdem::test
