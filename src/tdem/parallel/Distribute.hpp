#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/DomainGrid.hpp"

#include <cstdint>
#include <span>

namespace tdem {

/// The particles `indices` of `from`, in that order, every field kept, all local (a copy).
Particles selectedParticles(const Particles& from, std::span<const std::uint32_t> indices);

/// The particles of `whole` (the same bed on every rank) that `rank` owns in `grid`, in id order,
/// every field kept. Call setDerived() (DemSolver does) before using masses.
Particles ownedParticles(const Particles& whole, const DomainGrid& grid, int rank);

/// The particles each rank owns in `grid`, from `share`, this rank's part of a bed split over the
/// ranks any way (every particle on exactly one rank: a DEM run's own particles, rows of a file):
/// this rank's own particles in id order, every field kept, as ownedParticles() of the whole bed
/// gives them, with no rank holding more than its share and its owned ones. Collective.
Particles sendToOwners(const Particles& share, const DomainGrid& grid, const Communicator& comm);

/// Every rank's local particles, on rank 0, in global id order (the others get an empty store):
/// output of a distributed run in the form of a serial run's. Collective.
Particles gatherById(const Particles& local, const Communicator& comm);

/// gatherById() on every rank: the whole bed of a distributed run, in id order, every field kept
/// (each rank's output and the serial copy of GatheredBed). Collective.
Particles allParticlesById(const Particles& local, const Communicator& comm);

/// Reorders `particles` (all local) by ascending id.
void sortById(Particles& particles);

/// The box [low, high] of `particles`' centres (zero for none).
void boundingBox(const Particles& particles, Vec3& low, Vec3& high);

} // namespace tdem
