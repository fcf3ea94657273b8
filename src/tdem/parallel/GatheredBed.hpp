#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <memory>

namespace tdem {

/// A distributed run's whole state as a serial run holds it, on every rank: every rank's
/// particles in id order, the walls, and a serial DemSolver over them whose neighbour list carries
/// the gathered contact histories (by id pair) and whose particles keep the gathered forces and
/// torques. What a serial run would write (state.csv, contacts, summaries, frames, checkpoints)
/// is written from it, so a distributed run's files have a serial run's form, and a checkpoint
/// written from it restores into a serial solver or onto any rank count. Not movable: the solver
/// holds references to the members.
class GatheredBed {
public:
    /// Collective: every rank calls it at the same step.
    explicit GatheredBed(const DistributedDem& run);
    GatheredBed(const GatheredBed&) = delete;
    GatheredBed& operator=(const GatheredBed&) = delete;

    const DemSolver& solver() const noexcept { return *m_solver; }
    const Particles& particles() const noexcept { return m_particles; }

private:
    Particles m_particles;
    Walls m_walls;
    std::unique_ptr<DemSolver> m_solver;
};

} // namespace tdem
