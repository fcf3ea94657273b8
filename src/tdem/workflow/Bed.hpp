#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace tdem {

/// Everything a run holds: the bed, its container, materials (caseMaterials(): the spheres'
/// materials, then the walls bottom, side and plate; with [material] alone 0 and 1, 2, 3).
struct Bed {
    Particles particles;
    Walls walls;
    std::vector<Material> materials;
};

/// What the stages need of the whole bed once each rank holds its share (under MPI the run then
/// lets the whole bed go).
struct BedFacts {
    std::size_t count = 0;       ///< spheres in the whole bed
    double largest_radius = 0.0; ///< [m]; 0 for no sphere
    double rayleigh_time = 0.0;  ///< [s], rayleighTime() of the whole bed
};

/// `bed`'s facts (the same on every rank: every rank makes the same bed).
BedFacts factsOf(const Bed& bed);

/// The case's bed: read from particles.file, or inserted at random in the cylinder's lowest
/// part (the case reader has checked that it fits), with the container's walls.
Bed makeBed(const CaseConfig& config);

/// The case's step, gravity, skin and sum order (its default for a run on `ranks` MPI ranks:
/// sumOrderFor) for `bed`, which must hold a sphere; zero skins are left for the solver to
/// resolve (resolveSkins). Reads the bed only: a distributed run that does not resume hands
/// these to DistributedDem without a whole-bed solver.
DemSettings solverSettings(const CaseConfig& config, const Bed& bed, int ranks = 1);

/// A DEM solver over `bed` with solverSettings().
DemSolver makeSolver(const CaseConfig& config, Bed& bed, int ranks = 1);

/// Mechanical steps in `duration` (at least one). More than any run could take means the step
/// is far too small, a radius or modulus far off: a tdem::Error naming `key`, before a run that
/// would never end.
std::uint64_t stepsFor(double duration, double dt, const CaseConfig& config, std::string_view key);

/// Height of the wall called "plate" [m], 0 without one.
double plateHeight(const Walls& walls);

} // namespace tdem
