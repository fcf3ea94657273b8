#pragma once

#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/contact/ContactParameters.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/neighbor/NeighborList.hpp"
#include "tdem/neighbor/PartnerOrder.hpp"
#include "tdem/solver/BlockRange.hpp"
#include "tdem/solver/ContactConduction.hpp"
#include "tdem/solver/ExactSum.hpp"
#include "tdem/solver/StepExchange.hpp"
#include "tdem/solver/SumOrder.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace tdem {

struct DemSettings {
    Vec3 gravity{0.0, 0.0, -9.81}; ///< [m/s^2]
    double dt = 0.0;               ///< time step [s]; see rayleighTimeStep()
    /// Verlet skin [m]; 0 picks 0.01 of the smallest diameter. The vectorised pair loop costs
    /// the same for an entry that touches as for one that does not, so a short list pays: on the
    /// paper's dense bed 0.01 d lists 2.6 entries per particle, 0.025 d 2.9 and 0.1 d 3.65
    /// (docs/performance.md, "What was tried"); a rebuild comes every ~skin/(2 v dt) steps (every
    /// step checks), i.e. every ~10 000 steps for a sphere moving at 4 mm/s at dt = 0.5 us.
    double skin = 0.0;
    /// Largest skin [m] a list build may take while spheres move fast; 0: the smallest radius
    /// when `skin` is 0 too, else `skin` (a skin that was chosen is kept). Each build takes
    /// clamp(2 v_max dt kListSteps, skin, max_skin), v_max the fastest sphere's speed, so a list
    /// lasts ~kListSteps steps where it can: one sphere falling at 2 m/s would otherwise force a
    /// rebuild, which costs many steps' worth of the contact pass, every ~20 steps at the
    /// dense-bed skin.
    /// Settled beds keep `skin`.
    double max_skin = 0.0;
    /// Loops over fewer particles than this run on one thread: a few hundred spheres are faster
    /// serial than through OpenMP's fork and join (several per step). Results do not depend on it.
    std::size_t parallel_threshold = 2000;
    /// Renumber the particles along a Morton curve of their cells at every sort_interval-th
    /// neighbour-list build (the first build included); 0: never. Only beds that run parallel
    /// (>= parallel_threshold) are sorted: there neighbours far apart in memory make the two
    /// threads fight over cache lines, while a small bed's arrays fit in cache anyway (and keep
    /// the indices a caller gave them). A sort costs a fraction of a build. In a settled bed a
    /// list lasts thousands of steps and the order hardly decays; spheres in free fall rebuild
    /// every few steps, where sorting at every build is a large share of the time, while the
    /// order decays little in eight builds (docs/performance.md, "What was tried").
    std::size_t sort_interval = 8;
    /// Particles per block of the contact pass (PairBlocks); 0: PairBlocks::blockSize(n). The
    /// order of each particle's force sum follows the blocks, so results depend on this (to
    /// round-off) but not on the thread count. Tests use small blocks to exercise the entries
    /// that cross blocks.
    std::size_t block_size = 0;
    /// Beds from this size add each pair's force to both particles' sums entry by entry; smaller
    /// ones go row by row with i's sums in registers. The row's loop exit mispredicts about once
    /// a row, which on a bed larger than the cache also throws away the neighbours' loads in
    /// flight; in cache the adds' trips through memory cost more. The threshold lies between the
    /// bed sizes where each way was measured to win (docs/performance.md, "What was tried"). The
    /// sums' order differs (results to round-off), never with the thread count. Tests set it to
    /// exercise both.
    std::size_t flat_scatter_from = 10'000;
    /// How each particle's pair forces, torques and (with conduction) heat flows and each wall's
    /// force and heat flow are summed (SumOrder). `identity` stores every entry's terms and adds
    /// them in a second pass (docs/performance.md gives its cost); with it, block_size and
    /// flat_scatter_from change nothing in the results.
    SumOrder sum_order = SumOrder::blocks;
};

/// Fills a zero `skin` and `max_skin` of `settings` from the smallest radius of the bed [m] (the
/// rules DemSettings states): DemSolver's own defaults, which a distributed run takes from the
/// smallest radius over all ranks so that every rank lists with the same skin.
void resolveSkins(DemSettings& settings, double smallest_radius);

/// The Rayleigh time of the smallest, fastest particle: min over particles of t_R(R, material).
double rayleighTime(const Particles& particles, std::span<const Material> materials);

/// Hertz-Mindlin DEM of spheres with walls, integrated by velocity Verlet (docs/models.md, "Contact
/// mechanics").
///
/// One step, top to bottom:
///   1. v += dt/2 a, w += dt/2 alpha           (half kick with the forces of the last step)
///   2. x += dt v; walls move; t += dt          (drift)
///   3. rebuild the neighbour list if a particle moved more than skin/2 (history carried)
///   4. forces: each block of particles (PairBlocks) adds its listed pairs' Hertz-Mindlin forces
///      into its particles in entry order and puts those of pairs reaching a later block into
///      slots (parallel over blocks); then each block adds the slots aimed at it in slot order,
///      then its wall contacts in wall order, then gravity: an order fixed by the list, so the
///      result does not depend on the thread count. One thread finishes each block so right
///      after its own pairs (still in cache); several finish their shares after a barrier.
///   5. v += dt/2 a, w += dt/2 alpha           (second half kick, block by block with 4's sums)
///   6. with conduction enabled, on every every_n_steps-th step: the heat flows, summed in 4's
///      pass from conductances the pair loop computes beside the forces, advance T (explicit
///      Euler)
/// Steps 1-2 are one parallel region, 4-6 another: two fork/joins per step.
/// The contact force is evaluated with the half-step velocity (as LIGGGHTS and LAMMPS do).
/// As one rank of a distributed run (attachExchange(), parallel/DomainExchange) it steps its local
/// particles with ghosts after them: after 2 the ranks agree on 3 and the ghosts follow their
/// owners, a rebuild redistributes the particles first, and after 4 the walls' forces are summed
/// over the ranks. A serial solver has no exchange and tests a null pointer four times a step.
class DemSolver {
public:
    /// Steps a list should last at least, where max_skin allows (see DemSettings::max_skin):
    /// longer lists (more entries per step) against fewer rebuilds. Of the values tried from 20
    /// to 1000, 150 settled the paper's bed fastest (docs/performance.md, "What was tried").
    static constexpr double kListSteps = 150.0;
    /// Beds from this size on prefetch in the contact pass the neighbours its rows will read
    /// next (PairBlocks::reach() ahead), which the hardware prefetcher, following the row
    /// streams, brings too late once the bed is larger than the cache. On a bed that fits in the
    /// cache the hints are pure cost; the threshold lies between the sizes where they were
    /// measured to win and to lose (docs/performance.md, "What was tried").
    static constexpr std::size_t kPrefetchFromParticles = 50'000;

    /// Builds the first neighbour list and computes the forces (refresh()).
    DemSolver(Particles& particles, Walls& walls, std::vector<Material> materials,
              DemSettings settings);
    /// Marks a solver that a checkpoint is restored into (restoreCheckpoint) before any use.
    struct ForRestore {};
    /// The same without the first list and force pass, which a restore replaces: until one, the
    /// list is empty and the forces are as given. (A distributed resume restores the whole bed
    /// into such a solver and hands it to its ranks, DistributedDem::adopt.)
    DemSolver(Particles& particles, Walls& walls, std::vector<Material> materials,
              DemSettings settings, ForRestore /*unused*/);

    void step();
    void run(std::uint64_t steps) {
        for (std::uint64_t s = 0; s < steps; ++s) {
            step();
        }
    }

    double time() const noexcept { return m_time; }
    std::uint64_t stepCount() const noexcept { return m_steps; }
    double dt() const noexcept { return m_settings.dt; }
    const DemSettings& settings() const noexcept { return m_settings; }
    const NeighborList& neighbors() const noexcept { return m_neighbors; }
    const Particles& particles() const noexcept { return m_particles; }
    /// Mutable for the fields the DEM does not integrate (temperature, heat flow).
    Particles& particles() noexcept { return m_particles; }
    Walls& walls() noexcept { return m_walls; }
    const Walls& walls() const noexcept { return m_walls; }
    const std::vector<Material>& materials() const noexcept { return m_materials; }
    const ContactTable& contactTable() const noexcept { return m_table; }

    /// The touching contacts of the current state, in PairContacts/WallContacts order. With
    /// `gap_reach` > 0 [-] also the listed pairs whose surfaces are less than gap_reach *
    /// min(R_i, R_j) apart and wall entries less than gap_reach * R_i away, with overlap = -gap
    /// (as findContacts' reach; the list must reach them: setListReach).
    void contacts(PairContacts& pairs, WallContacts& wall_contacts, double gap_reach = 0.0) const;
    /// The same contacts with the force of each on its particle i [N] (a pair's j feels minus
    /// it; a wall contact's particle is i): Hertz-Mindlin at the current state with the
    /// tangential springs as they are (no slip added), for stresses of a saved bed. Not used by
    /// the step, which never stores per-contact forces.
    void contactForces(PairContacts& pairs, std::vector<Vec3>& pair_force,
                       WallContacts& wall_contacts, std::vector<Vec3>& wall_force) const;
    /// Elastic energy stored in all contacts (Hertz normal and tangential springs) [J].
    double elasticEnergy() const;
    /// Gravitational potential energy -m g.x of the local particles [J].
    double gravitationalEnergy() const noexcept;
    /// Largest overlap / radius ratio over the current contacts (walls included).
    double maxRelativeOverlap() const;

    /// Renumbers the particles along a Morton (Z-order) curve of their neighbour cells and
    /// relabels the neighbour list to match: a pure relabelling (the state by `id` is unchanged,
    /// bit for bit). step() and refresh() call it as sort_interval asks; forces are not touched.
    void sortParticles();
    /// How many times sortParticles() has renumbered the particles: index k names another
    /// particle after each (the Python module's views say when theirs went stale).
    std::uint64_t renumberings() const noexcept { return m_renumberings; }

    /// Recomputes forces for the current state (after particles were changed from outside). May
    /// renumber the particles (sort_interval); `id` stays the identity.
    void refresh();

    /// Conducts heat through the contacts inside the contact pass from the next step on (see
    /// ContactConduction; `conduction` was made for this solver's materials and walls). With a
    /// gas or radiation, the list's reach becomes conduction.listReach() of the largest sphere.
    void enableConduction(ContactConduction conduction);
    /// Lists from the next step on also the pairs and wall entries up to `reach` [m] beyond the
    /// skin (NeighborList::build), for heat across gaps (gas, radiation); 0 (the default): the
    /// touching contacts' list. The first step after a change rebuilds the list. On a rank of a
    /// distributed run every rank must set the same reach, and the exchange's ghost layer must
    /// cover it (DecompositionSettings::list_reach).
    void setListReach(double reach);
    double listReach() const noexcept { return m_list_reach; }
    /// Says that the list put back from a checkpoint (restoreState) was built with the reach set
    /// now, so the rebuild setListReach asked for is not needed (the run continues bit for bit).
    void listReachRestored() noexcept { m_reach_pending = false; }

    /// The conduction enabled, with its heat books; null when none.
    const ContactConduction* conduction() const noexcept {
        return m_conduction ? &*m_conduction : nullptr;
    }
    ContactConduction* conduction() noexcept { return m_conduction ? &*m_conduction : nullptr; }

    /// Runs this solver as one rank of a distributed run from now on (null: serial again), and
    /// recomputes the forces through it (a collective call). The exchange must outlive the
    /// solver's use of it. Conduction (enableConduction, before or after) runs distributed too:
    /// the ghosts bring their owners' temperatures, each rank advances its own particles, the
    /// stability check is the maximum over the ranks and the heat books the sums of the ranks'
    /// parts in rank order (StepExchange::sumInRankOrder), the same on every rank.
    void attachExchange(StepExchange* exchange);
    const StepExchange* exchange() const noexcept { return m_exchange; }
    /// The largest `value` over the ranks of a distributed run (exact: a maximum rounds
    /// nothing); `value` in a serial run. Collective under MPI.
    double maxOverRanks(double value) const {
        return m_exchange != nullptr ? m_exchange->globalMax(value) : value;
    }

    /// Called at the end of every step (e.g. coupled heat every n steps); empty: nothing.
    void setAfterStep(std::function<void()> hook) { m_after_step = std::move(hook); }
    /// Puts back a saved clock and neighbour list (checkpoints) without recomputing anything: the
    /// particles' forces and torques, restored with them, are those the next step() kicks with,
    /// so the run continues bit for bit.
    void restoreState(double time, std::uint64_t steps, NeighborList neighbors) {
        m_time = time;
        m_steps = steps;
        m_neighbors = std::move(neighbors);
        m_neighbors.setBlockSize(m_settings.block_size);
        m_partner_order_stale = true;
    }

private:
    void rebuildNeighbors();
    /// Steps 4-6 of step() (`kick`: 5; `heat`: 6); refresh() computes forces only.
    void forcePass(bool kick, bool heat);
    /// forcePass()'s arrays sized for the list (and, in identity order, the partner order).
    void prepareForcePass(bool heat);
    /// finishBlock()'s first part in blocks order: the cross slots aimed at block b, in slot
    /// order, into its particles' sums.
    template <bool kHeat>
    void addCrossSlots(std::size_t b) noexcept;
    /// The first block of thread t's share of the entries (t = threads: the block count).
    std::size_t firstBlockOfShare(std::size_t t, std::size_t threads) const noexcept;
    /// forcePass()'s pairs of block b: its particles' sums from the block's own entries, and
    /// the cross entries' forces into their slots (PairBlocks), on one thread. `kFlat`: entry by
    /// entry (DemSettings::flat_scatter_from).
    /// `kIdentity` (SumOrder::identity): the entries' terms into the per-entry arrays instead,
    /// no sums.
    template <bool kHeat, bool kFlat, bool kIdentity>
    void pairBlock(std::size_t b) noexcept;
    /// SumOrder::identity: particles [begin, end)'s force, torque axis sum (and with kHeat heat
    /// flow and conductance sum) from the per-entry terms in PartnerOrder's order.
    template <bool kHeat>
    void sumByPartner(std::size_t begin, std::size_t end) noexcept;
    /// The walls' forces (and with `heat` heat flows into the bed) from the blocks' parts, summed
    /// as sum_order says, over the ranks too.
    void sumWallTotals(bool heat);
    /// The rest of forcePass() for block b, on one thread, once the pairs of every block reaching
    /// into it are done (the earlier blocks' on one thread, all on several): the cross slots
    /// aimed at it, the torques, the walls, the kick.
    /// (Its std::visit over the wall shapes throws only on a valueless variant, which one of
    /// plain shapes never becomes.)
    template <bool kHeat, bool kIdentity>
    void finishBlock(std::size_t b, bool kick, // NOLINT(bugprone-exception-escape)
                     double& heat_ratio) noexcept;
    /// Throws when the last heat pass's largest dt sum_j k_ij / C_i exceeded 1; books it else.
    void finishHeatStep(double heat_dt, double heat_ratio);
    /// v += dt/2 (F/m + g), w += dt/2 T/I for particle i: the one kick formula. 1/m is
    /// 2/5 R^2 / I: multiplications, where a stored 1/m would cost 8 bytes per particle and 1/m
    /// from m a division.
    void kickOne(std::size_t i, double half_dt) noexcept {
        Particles& p = m_particles;
        const double inv_mass = 0.4 * p.radius[i] * p.radius[i] * p.inv_inertia[i];
        p.velocity[i] += (p.force[i] * inv_mass + m_settings.gravity) * half_dt;
        p.angular_velocity[i] += p.torque[i] * (p.inv_inertia[i] * half_dt);
    }

    Particles& m_particles;
    Walls& m_walls;
    std::vector<Material> m_materials;
    ContactTable m_table;
    DemSettings m_settings;
    NeighborList m_neighbors;
    double m_time = 0.0;
    std::uint64_t m_steps = 0;
    std::uint64_t m_renumberings = 0;
    std::function<void()> m_after_step;
    StepExchange* m_exchange = nullptr; ///< the other ranks (null: a serial run)
    bool m_parallel = false;
    bool m_one_material = false; ///< every particle of material 0: the vectorised pair loop
    // Per cross slot (PairBlocks), recomputed every step: the force on i of the slot's entry,
    // and i. Both bodies' torques are -R n x F_t = -R n x F (lever -R_i n on i, +R_j n on j with
    // the force reversed), so j's is recomputed from the positions rather than stored.
    std::vector<Vec3> m_cross_force;
    std::vector<std::uint32_t> m_cross_source;
    // Per block and wall (block-major), the force of the block's wall contacts on its particles:
    // the wall's total is their sum in block order, fixed whatever the thread count.
    std::vector<Vec3> m_block_wall_force;
    std::optional<ContactConduction> m_conduction;
    double m_list_reach = 0.0;               ///< setListReach
    bool m_reach_pending = false;            ///< the list lacks m_list_reach until the next rebuild
    std::vector<double> m_cross_conductance; ///< per cross slot [W/K]
    /// Per particle, sum_j k_ij [W/K], only for the stability check (dt sum_j k_ij / C_i <= 1):
    /// single precision (7 digits) is plenty there and saves 4 bytes per particle.
    std::vector<float> m_conductance_sum;
    std::vector<double> m_block_wall_heat; ///< per block and wall, heat into the bed [W]
    std::vector<double> m_wall_heat_flow;
    std::vector<double> m_thread_heat_ratio;
    std::vector<std::size_t> m_share_start; ///< per thread, its share's first block; then the count
    /// Per thread, the blocks of its share not yet taken: for the pairs, then for the finish.
    std::vector<BlockRange> m_block_ranges;
    // SumOrder::identity: each entry's force on i and torque axis (component by component, as
    // the pair loop writes them) and conductance, the order of each particle's sums, and each
    // block and wall's exact parts of the walls' totals.
    std::array<std::vector<double>, 3> m_entry_force;
    std::array<std::vector<double>, 3> m_entry_axis;
    std::vector<double> m_entry_conductance;
    PartnerOrder m_partner_order;
    bool m_partner_order_stale = true; ///< the list or the particles' order changed since
    std::vector<ExactVec3> m_block_wall_exact_force;
    std::vector<ExactSum> m_block_wall_exact_heat;

public:
    /// Heap bytes of the solver's per-entry arrays and its neighbour list (not the particles),
    /// for memory-per-particle reports.
    std::size_t memoryBytes() const noexcept;
};

} // namespace tdem
