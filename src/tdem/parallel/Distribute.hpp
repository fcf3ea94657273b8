#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/DomainGrid.hpp"

namespace tdem {

/// The particles of `whole` (the same bed on every rank) that `rank` owns in `grid`, in id order,
/// every field kept. Call setDerived() (DemSolver does) before using masses.
Particles ownedParticles(const Particles& whole, const DomainGrid& grid, int rank);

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
