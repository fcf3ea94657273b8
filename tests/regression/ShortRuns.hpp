#pragma once

// Cases that run in a blink, for tests of the command line around a run rather than of the run's
// physics.

namespace tdem::test {

/// Two spheres from bed.csv (kShortRunBed) falling for 1e-4 s, no container.
constexpr const char* kShortRunCase = R"([container]
type = "none"
[particles]
file = "bed.csv"
[simulate]
duration = 1e-4
)";

/// Two spheres apart, 1 mm radius.
constexpr const char* kShortRunBed = "x,y,z,radius\n0,0,0.001,0.001\n0.003,0,0.001,0.001\n";

/// 30 spheres inserted in a cylinder and let fall for 0.02 s (not yet on the floor); the
/// [output] section and any other stage are left to the test.
constexpr const char* kFallingBedCase = R"([material]
youngs_modulus = 5.0e8
[container]
radius = 0.01
height = 0.1
[particles]
count = 30
seed = 2
[settle]
max_time = 0.02
min_time = 0.01
)";

} // namespace tdem::test
