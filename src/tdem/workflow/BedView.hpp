#pragma once

#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/parallel/GatheredBed.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <functional>
#include <memory>

namespace tdem {

/// How the stages see the whole bed and write their files, whatever the rank count. In a serial
/// run it is the run's solver itself (nothing copied, the serial path unchanged). As one rank of
/// a distributed run (`mpirun -np N tdem run`) the whole bed is gathered in id order on rank 0
/// (GatheredBed) when a stage writes a file, rank 0 alone writes, what every rank decides on is
/// reduced to the few numbers it needs (meanKineticEnergy) or, for a bed the heat stage goes on
/// from, left in each rank's share (heatShare), and a failure on one rank becomes
/// the same tdem::Error on every rank, so that all stop at the same point with one message.
/// Every call that says "collective" must be made by every rank at the same point of the run,
/// which holds because every decision a stage takes comes from values that are the same on every
/// rank (wall forces summed in rank order, maxima, sums over the particles in id order).
class BedView {
public:
    /// A serial run: `solver` steps the whole bed.
    explicit BedView(DemSolver& solver) : m_solver(&solver) {}
    /// One rank of a distributed run.
    explicit BedView(DistributedDem& run) : m_solver(&run.solver()), m_run(&run) {}

    bool distributed() const noexcept { return m_run != nullptr; }
    /// Whether this rank writes the run's files (rank 0).
    bool writes() const noexcept { return m_comm.rank() == 0; }
    const Communicator& communicator() const noexcept { return m_comm; }

    /// The whole bed's solver in its current state: the run's own in a serial run; under MPI a
    /// serial copy gathered now on rank 0 (valid until the next call), on the other ranks a
    /// solver over no particles with the run's walls, time and step: what is computed from it
    /// belongs inside onWriter(). Collective.
    const DemSolver& whole();
    /// This rank's share of a bed the static heat stage goes on from (SavedBed, heatBed), every
    /// field kept, copied: in a serial run the whole bed in the solver's order; under MPI
    /// ownParticles(), so that no rank holds the whole bed (heatBed sends the shares where its
    /// own decomposition puts them).
    Particles heatShare() const;
    /// This rank's own particles (no ghosts) in id order, every field kept, copied: under MPI
    /// its share of the bed, in a serial run the whole bed (a ParaView frame's piece).
    Particles ownParticles() const;
    /// The run's simulated time [s], the same on every rank.
    double time() const noexcept { return m_solver->time(); }

    /// The whole bed's mean kinetic energy per particle [J], under MPI summed in id order on
    /// rank 0 from each particle's energy (as a serial run of a bed below the renumbering size
    /// sums them) and sent to every rank, so that every rank takes settle's decision alike.
    /// Collective.
    double meanKineticEnergy() const;
    /// The whole bed's stored heat sum_i C_i T_i [J] (HeatBalance.hpp's storedHeat), under MPI
    /// over the gathered particles in id order, the same bits on every rank (the coupled heat
    /// books). Collective.
    double storedHeat() const;

    /// Runs `write` on rank 0; an error there (a tdem::Error or a file system error) is thrown
    /// as the same tdem::Error on every rank. Collective.
    void onWriter(const std::function<void()>& write) const;
    /// Runs `check` on every rank; where it throws a tdem::Error on some, the error of the
    /// lowest such rank is thrown on every rank. Collective.
    void together(const std::function<void()>& check) const;

private:
    DemSolver* m_solver;
    DistributedDem* m_run = nullptr;
    Communicator m_comm;
    std::unique_ptr<GatheredBed> m_gathered;
};

/// BedView::onWriter() with no bed: runs `write` on rank 0 of `comm`; an error there (a
/// tdem::Error or a file system error) is thrown as the same tdem::Error on every rank. On one
/// rank `write` runs as it is. Collective.
void onFirstRank(const Communicator& comm, const std::function<void()>& write);

/// BedView::together() with no bed: runs `check` on every rank of `comm`; where it throws a
/// tdem::Error on some, the error of the lowest such rank is thrown on every rank. Collective.
void onEveryRank(const Communicator& comm, const std::function<void()>& check);

} // namespace tdem
