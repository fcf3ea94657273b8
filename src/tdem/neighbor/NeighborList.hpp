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
/// particles whose surface is within `skin` of it, ascending.
///
/// The list stays valid while no particle has moved more than skin/2 and no particle plus wall
/// displacement exceeds the skin (needsRebuild()); rebuilding carries the history of every pair
/// that is still listed, so contacts survive rebuilds.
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

    void build(const Particles& particles, const Walls& walls_in, double skin);
    bool needsRebuild(const Particles& particles, const Walls& walls_in) const noexcept;
    /// The same test given the largest particle displacement since the last build, for callers
    /// that measure it in a pass they make anyway.
    bool needsRebuild(double max_displacement, const Walls& walls_in) const noexcept;
    /// Particle positions at the last build.
    const std::vector<Vec3>& referencePositions() const noexcept { return m_reference_positions; }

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

    /// What build() last used and needsRebuild() compares against. With the public arrays this is
    /// the list's whole state (the grid and the old arrays are scratch), so a checkpoint that
    /// saves both continues exactly.
    struct Reference {
        double skin = 0.0;
        std::size_t builds = 0;
        std::vector<Vec3> positions;
        std::vector<Vec3> wall_points;
    };
    Reference reference() const {
        return {m_skin, m_builds, m_reference_positions, m_reference_wall_points};
    }
    /// Puts back a saved reference (after the public arrays were put back); does not rebuild.
    void restoreReference(Reference saved) {
        m_skin = saved.skin;
        m_builds = saved.builds;
        m_reference_positions = std::move(saved.positions);
        m_reference_wall_points = std::move(saved.wall_points);
        m_blocks.build(row_start, neighbor, m_block_size);
    }

private:
    void buildPairs(const Particles& particles);
    void releaseScratch();
    void buildWalls(const Particles& particles, const Walls& walls_in);

    double m_skin = 0.0;
    std::size_t m_builds = 0;
    CellGrid m_grid;
    std::vector<Vec3> m_reference_positions;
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
