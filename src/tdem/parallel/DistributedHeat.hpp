#pragma once

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/DomainGrid.hpp"
#include "tdem/parallel/GhostExchange.hpp"
#include "tdem/parallel/HypreSolve.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/solver/HeatSettings.hpp"
#include "tdem/solver/HeatSteady.hpp"
#include "tdem/thermal/ConductanceGraph.hpp"
#include "tdem/thermal/WallPath.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace tdem {

/// The static heat stage's network over the ranks (docs/reliability.md, "Heat under MPI"). Every
/// rank constructs it from its share of the bed (a SavedBed: any split of the bed's particles
/// over the ranks, each particle on one rank, setDerived called, temperatures and sources set), so
/// that no rank holds the whole bed; the shares go to the owners of a DomainGrid over the bed's
/// box (as DistributedDem's), and each rank then owns the particles of its sub-domain in id
/// order, whatever the split it was given, fetches as ghosts the particles of other
/// ranks within the contact reach, finds its particles' contacts among them and builds their
/// conductances with ConductanceGraph (the same formulas on the same positions as a serial run's
/// network, so a pair across a cut has the same conductance, bit for bit, on both ranks). A rank
/// owns the matrix rows of its particles, numbered by rank offset + local position.
///
/// The steady solve and each implicit step are one hypre BoomerAMG-PCG solve (HyprePcg, relative
/// tolerance kHypreRelativeTolerance); the explicit step exchanges the ghosts' temperatures each
/// step. Each particle's heat flow is summed over its links in the order of its partners' ids,
/// and every total (wall heat flows, stored heat, the books) over particles in id order, so no
/// result depends on where the cuts fall. Every method is collective.
class DistributedHeat {
public:
    /// `share`: this rank's part of the bed, all local (each particle on exactly one rank, split
    /// any way: sendToOwners). `walls` and `conditions` as for ConductanceGraph::build;
    /// `contact_reach` as for findContacts (a gas's cutoff, 0 in vacuum). `grid`:
    /// decompositionFor() unless given.
    DistributedHeat(const Particles& share, std::vector<Material> materials, const Walls& walls,
                    std::vector<WallThermalCondition> conditions, HeatSettings settings,
                    double contact_reach, std::optional<DomainGrid> grid = std::nullopt);
    ~DistributedHeat();
    DistributedHeat(const DistributedHeat&) = delete;
    DistributedHeat& operator=(const DistributedHeat&) = delete;

    /// solveSteadyState() over the ranks (its Picard iterations with a kappa(T)): the steady
    /// temperatures of this rank's particles into `temperature` (localCount() of them), and
    /// their heat flows (the residuals) into `heat_flow` unless null.
    SteadyState solveSteady(std::vector<double>& temperature,
                            std::vector<double>* heat_flow = nullptr);
    /// The same, with the steady temperatures and heat flows (the residuals) of every particle
    /// gathered into `whole` (every rank's copy, in id order).
    SteadyState solveSteady(Particles& whole);

    /// One step of length dt [s] of HeatSettings::method (HeatSolver's scheme and books).
    void step(double dt);
    /// HeatSolver::advance(): equal steps no longer than `max_dt`. Returns the step count.
    std::size_t advance(double duration, double max_dt);
    /// The same, then the temperatures and heat flows of every particle gathered into `whole`
    /// (every rank's copy, in id order).
    std::size_t advance(Particles& whole, double duration, double max_dt);
    /// The books so far (HeatSolver's, bit for bit where the flows are). The steps' wall flows
    /// are gathered here (and every kStepsPerBooking steps), not each step.
    HeatBalance balance();

    /// explicitStableTimeStep() of the whole network, its bits: each particle's conductances
    /// summed over its pair links in its partners' id order, then its wall links, as the serial
    /// network sums them; the minimum over the ranks.
    double explicitBound() const;
    /// wallPath() of the whole network without gathering it: the components of the pair links
    /// (touching or not) found within each rank and joined across the cuts through the ghosts
    /// until no rank changes a flag (as many rounds as the longest chain of cuts a component
    /// crosses, plus one); the counts summed over the ranks.
    WallPath wallPath(std::size_t first_wall, std::size_t second_wall);
    /// The bed on rank 0 (an empty store elsewhere), in id order, every field as the shares
    /// given had it but the temperatures: `temperature` (localCount() of them, this rank's).
    Particles bedOnRoot(std::span<const double> temperature) const;

    /// Steps whose wall link flows are kept before they are gathered into the books.
    static constexpr std::size_t kStepsPerBooking = 256;

    /// This rank's particles: [0, localCount()) its own, then ghosts.
    const Particles& particles() const noexcept { return m_particles; }
    const ConductanceGraph& graph() const noexcept { return m_graph; }
    /// The pairs with a particle of this rank (a pair across a cut is on both ranks) and the wall
    /// contacts of this rank's particles: the contacts the graph was built from.
    const PairContacts& pairs() const noexcept { return m_pairs; }
    const WallContacts& wallContacts() const noexcept { return m_wall_contacts; }
    const DomainGrid& grid() const noexcept { return m_grid; }
    /// The last hypre solve's iterations and residual.
    const KrylovReport& lastSolve() const noexcept { return m_last_solve; }

private:
    struct Link {
        std::uint32_t partner;
        double conductance;
    };
    void buildLinks();
    /// With a kappa(T): the graph and the links at m_particles' temperatures (ghosts current);
    /// the implicit matrix and the explicit bound made anew.
    void evaluateConductances();
    /// The steady temperatures of the network as it stands (locals and ghosts).
    std::vector<double> steadyTemperatures(std::span<const double> label);
    void shareWithGhosts(std::vector<double>& values);
    double heatFlowOf(std::size_t p, std::span<const double> temperature) const;
    void finishStep(double dt, std::span<const double> booked);
    void bookWallFlows();
    void solveImplicit(double dt, double theta, std::vector<double>& booked);
    void checkStability(double dt);
    std::vector<double> clusterLabels();
    /// Per channel, every particle's value the least of its component's (joined by the pairs
    /// `joins` accepts) over every rank; `channels` hold locals' values (ghosts' are fetched).
    template <class Joins>
    void spreadLeast(const Joins& joins, std::vector<std::vector<double>>& channels);
    void setFloatingTemperatures(std::span<const double> label, std::vector<double>& temperature);
    std::unique_ptr<HyprePcg> steadyMatrix(std::span<const double> label, std::vector<double>& row);
    /// Every wall's heat flow into the bed at `temperature`, its links summed in id order.
    std::vector<double> wallHeatFlows(std::span<const double> temperature) const;
    void gatherInto(Particles& whole, std::span<const double> temperature,
                    std::span<const double> heat_flow) const;

    Communicator m_comm;
    DomainGrid m_grid;
    Particles m_particles;
    GhostExchange m_ghosts;
    std::vector<Material> m_materials;
    HeatSettings m_settings;
    PairContacts m_pairs;
    WallContacts m_wall_contacts;
    ConductanceGraph m_graph;
    std::vector<double> m_capacity;
    // Each local particle's links, partners in id order (CSR), and its wall links.
    std::vector<std::uint32_t> m_link_offsets;
    std::vector<Link> m_links;
    int m_row_first = 0;                  ///< global row of local particle 0
    std::vector<int> m_row;               ///< global row of every particle here (locals and ghosts)
    std::vector<double> m_wall_heat_in;   ///< per wall [J]
    std::vector<double> m_wall_heat_flow; ///< last step's, per wall [W]
    std::vector<double> m_pending_flow;   ///< per step not yet booked, per wall link [W]
    std::vector<double> m_pending_dt;     ///< those steps' dt [s]
    double m_source_total = 0.0;          ///< sum of every particle's source, id order [W]
    double m_source_heat_in = 0.0;
    double m_time = 0.0;
    double m_stable_dt = -1.0; ///< the explicit bound over every rank (< 0: not yet computed)
    std::unique_ptr<HyprePcg> m_implicit;
    double m_implicit_scaled_dt = 0.0;
    KrylovReport m_last_solve;
};

} // namespace tdem
