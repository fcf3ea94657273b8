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

} // namespace tdem::test
