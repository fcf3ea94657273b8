#pragma once

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/parallel/DomainExchange.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace tdem {

/// The grid a bed is decomposed with on `ranks` ranks: `forced` if given (its product must be
/// `ranks`), else chooseGridShape() over the bed's bounding box; planes evenly over that box
/// (the first redistribution balances them). Every rank computes the same.
DomainGrid decompositionFor(const Particles& whole, int ranks, std::optional<GridShape> forced,
                            double min_width);
/// The same over the box [low, high] of a bed's centres (one spread over the ranks: the box of
/// the shares' boxes).
DomainGrid decompositionFor(const Vec3& low, const Vec3& high, int ranks,
                            std::optional<GridShape> forced, double min_width);

/// One rank's share of a distributed DEM run: its particles (those of `whole` it owns, then
/// ghosts), its copy of the walls, the DomainExchange and the DemSolver stepping them. Every rank
/// constructs it with the same `whole` bed (same seed, same bed: the rank count does not enter)
/// and then calls step() in lockstep. Not movable: the solver holds references to the members.
class DistributedDem {
public:
    /// `settings`' zero skins are filled from the whole bed's smallest radius (resolveSkins), so
    /// every rank lists with the same. `grid`: decompositionFor() unless given. Coupled heat
    /// (solver().enableConduction) may be enabled after; with a gas its list reaches past the
    /// skin, which `decomposition.list_reach` must cover (ContactConduction::listReach of the whole
    /// bed's largest radius). Collective.
    DistributedDem(const Particles& whole, Walls walls, std::vector<Material> materials,
                   DemSettings settings, std::optional<DomainGrid> grid = std::nullopt,
                   DecompositionSettings decomposition = {});
    DistributedDem(const DistributedDem&) = delete;
    DistributedDem& operator=(const DistributedDem&) = delete;

    /// Takes the state of `whole`, a serial solver over the same bed in the state this run was
    /// constructed from (a checkpoint restored into it): its clock, walls, forces and torques
    /// (by id) and contact histories (by id pair), so that the next step kicks with the saved
    /// forces and springs, as a serial resume does. Collective only in that nothing is sent.
    void adopt(const DemSolver& whole);

    DemSolver& solver() noexcept { return *m_solver; }
    const DemSolver& solver() const noexcept { return *m_solver; }
    /// This rank's particles: [0, localCount()) its own, then ghosts.
    const Particles& particles() const noexcept { return m_particles; }
    const Walls& walls() const noexcept { return m_walls; }
    const DomainExchange& exchange() const noexcept { return *m_exchange; }
    const Communicator& communicator() const noexcept { return m_exchange->communicator(); }

private:
    Particles m_particles;
    Walls m_walls;
    std::unique_ptr<DomainExchange> m_exchange;
    std::unique_ptr<DemSolver> m_solver;
};

} // namespace tdem
