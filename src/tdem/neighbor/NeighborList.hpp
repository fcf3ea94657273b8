#pragma once

#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/core/Vec3.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/neighbor/CellGrid.hpp"
#include "tdem/neighbor/PairBlocks.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace tdem {

/// Verlet half list with a skin, plus per-wall candidate lists, each entry carrying its contact's
/// tangential history.
///
/// Pairs: row i holds the j > i with |x_i - x_j| < R_i + R_j + skin, ascending (CSR:
/// entries row_start[i] .. row_start[i+1]). blocks() indexes the entries whose j lies in a later
/// block of particles, so the contact pass sums every particle's forces in an order fixed by the
/// list (PairBlocks): the result does not depend on the thread count. Walls: per wall, the
/// particles whose surface is within `skin` of it, ascending. Ghosts (Particles::localCount() on)
/// have empty rows and no wall entries: they appear only as the j of a local particle's row.
///
/// The list stays valid while no particle has moved more than skin/2 and no particle plus wall
/// displacement exceeds the skin (needsRebuild()). The particles' displacement is bounded by the
/// path of the fastest one, summed step by step (addStep()), not measured against stored
/// positions: that costs no memory per particle, and a bed at rest still keeps its list for
/// tens of thousands of steps. Rebuilding carries the history of every pair that is still
/// listed, so contacts survive rebuilds.
class NeighborList {
public:
    struct WallEntries {
        std::vector<std::uint32_t> particle;
        std::vector<TangentialHistory> history;
    };

    std::vector<std::uint32_t> row_start;
    std::vector<std::uint32_t> neighbor;
    std::vector<TangentialHistory> history;
    std::vector<WallEntries> walls;

    /// `reach` [m] >= 0 widens what is listed beyond the skin, without changing when the list
    /// must be rebuilt: pairs with |x_i - x_j| < R_i + R_j + skin + reach and wall entries within
    /// skin + reach (a gas's lens cutoff, which conducts across gaps: DemSolver::setListReach).
    void build(const Particles& particles, const Walls& walls_in, double skin, double reach = 0.0);
    /// Records a step in which no particle moved farther than `max_step` [m] (the fastest one's
    /// |v| dt): the bound on every displacement since the build grows by that and the step's
    /// rounding.
    void addStep(double max_step) noexcept {
        m_moved += max_step + kRoundingPerStep * (m_extent + m_moved);
    }
    /// True when the list may miss a contact: never built for `particle_count` particles or for
    /// these walls, 2 moved() > skin, or moved() plus a wall's displacement > skin.
    bool needsRebuild(std::size_t particle_count, const Walls& walls_in) const noexcept;
    /// The bound on any particle's displacement since the last build [m].
    double moved() const noexcept { return m_moved; }

    /// Relabels the list after the particles were reordered by Particles::permute(order) (new
    /// index k = old order[k]): rows, histories, wall entries and reference positions follow
    /// their particles, exactly (no rebuild). A pair whose new indices are reversed moves to the
    /// other particle's row with its spring force negated (it is the force on the row's particle).
    void permute(std::span<const std::uint32_t> order);

    std::size_t pairEntries() const noexcept { return neighbor.size(); }
    /// The particle blocks and cross entries of the current rows (derived from them).
    const PairBlocks& blocks() const noexcept { return m_blocks; }
    /// Particles per block from now on (0: PairBlocks::blockSize(n)); re-indexes the current rows.
    void setBlockSize(std::size_t particles) {
        m_block_size = particles;
        if (!row_start.empty()) {
            m_blocks.build(row_start, neighbor, m_block_size);
        }
    }
    std::size_t builds() const noexcept { return m_builds; }
    double skin() const noexcept { return m_skin; }
    /// The reach of the last build (0 for a list a checkpoint put back).
    double reach() const noexcept { return m_reach; }

    /// What build() last used and needsRebuild() compares against. With the public arrays this is
    /// the list's whole state (the grid and the old arrays are scratch), so a checkpoint that
    /// saves both continues exactly.
    struct Reference {
        double skin = 0.0;
        std::size_t builds = 0;
        double moved = 0.0;  ///< moved()
        double extent = 0.0; ///< largest |coordinate| at the build [m]
        std::vector<Vec3> wall_points;
    };
    Reference reference() const {
        return {m_skin, m_builds, m_moved, m_extent, m_reference_wall_points};
    }
    /// Puts back a saved reference (after the public arrays were put back); does not rebuild.
    void restoreReference(Reference saved) {
        m_skin = saved.skin;
        m_builds = saved.builds;
        m_moved = saved.moved;
        m_extent = saved.extent;
        m_reference_wall_points = std::move(saved.wall_points);
        m_blocks.build(row_start, neighbor, m_block_size);
    }

private:
    void buildPairs(const Particles& particles);
    void releaseScratch();
    void buildWalls(const Particles& particles, const Walls& walls_in);

    /// x += v dt rounds each coordinate by half an ulp: a step can move a particle that much
    /// farther than |v| dt, relative to the coordinates' size (sqrt(3) 2^-53, with margin).
    static constexpr double kRoundingPerStep = 0x1p-51;

    double m_skin = 0.0;
    double m_reach = 0.0;
    std::size_t m_builds = 0;
    double m_moved = 0.0;
    double m_extent = 0.0;
    CellGrid m_grid;
    std::vector<Vec3> m_reference_wall_points;
    PairBlocks m_blocks;
    std::size_t m_block_size = 0;
    // Previous lists, used while a rebuild carries the histories over (empty between builds).
    std::vector<std::uint32_t> m_old_row_start;
    std::vector<std::uint32_t> m_old_neighbor;
    std::vector<TangentialHistory> m_old_history;

public:
    /// Heap bytes the list holds (capacity of its arrays, the cell grid's scratch excepted), for
    /// memory-per-particle reports.
    std::size_t memoryBytes() const noexcept;
};

} // namespace tdem
