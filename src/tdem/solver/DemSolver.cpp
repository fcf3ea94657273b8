#include "tdem/solver/DemSolver.hpp"

#include "tdem/contact/HertzMindlin.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/neighbor/MortonOrder.hpp"
#include "tdem/solver/CoupledRadiation.hpp"
#include "tdem/solver/PairForceKernel.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <omp.h>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace tdem {

double rayleighTime(const Particles& particles, std::span<const Material> materials) {
    double t = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        t = std::min(t, rayleighTime(materials[particles.material[i]], particles.radius[i]));
    }
    return t;
}

DemSolver::DemSolver(Particles& particles, Walls& walls, std::vector<Material> materials,
                     DemSettings settings)
    : DemSolver(particles, walls, std::move(materials), settings, ForRestore{}) {
    refresh();
}

DemSolver::DemSolver(Particles& particles, Walls& walls, std::vector<Material> materials,
                     DemSettings settings, ForRestore /*unused*/)
    : m_particles(particles), m_walls(walls), m_materials(std::move(materials)),
      m_table(m_materials), m_settings(settings) {
    if (!(m_settings.dt > 0.0) || !std::isfinite(m_settings.dt)) {
        throw Error("DEM: the time step must be positive and finite");
    }
    for (const Wall& wall : m_walls.walls) {
        if (wall.material >= m_materials.size()) {
            throw Error("DEM: wall '" + wall.name + "' uses an undefined material");
        }
    }
    m_particles.setDerived(m_materials);
    m_parallel = m_particles.size() >= m_settings.parallel_threshold;
    // Materials never change during a run (a permutation moves them with their particles).
    m_one_material = std::all_of(m_particles.material.begin(), m_particles.material.end(),
                                 [](std::uint16_t m) { return m == 0; });
    const auto smallest = std::min_element(particles.radius.begin(), particles.radius.end());
    resolveSkins(m_settings, smallest == particles.radius.end() ? 0.02 : *smallest);
    m_neighbors.setBlockSize(m_settings.block_size);
}

void resolveSkins(DemSettings& settings, double smallest_radius) {
    if (settings.max_skin <= 0.0) {
        settings.max_skin = settings.skin <= 0.0 ? smallest_radius : settings.skin;
    }
    if (settings.skin <= 0.0) {
        settings.skin = std::min(0.02 * smallest_radius, settings.max_skin);
    }
    if (!(settings.max_skin >= settings.skin) || !std::isfinite(settings.max_skin)) {
        throw Error(fmt::format("DEM: the largest skin ({} m) must be finite and at least the "
                                "skin ({} m)",
                                settings.max_skin, settings.skin));
    }
}

void DemSolver::attachExchange(StepExchange* exchange) {
    m_exchange = exchange;
    if (m_steps == 0) {
        // The constructor's pass advanced the fresh list's springs by one dt; this pass will
        // again. Cleared first, they are advanced once, as a serial solver's construction does,
        // so a bed that starts in sliding contact runs as the serial one. (A resume puts its
        // springs back afterwards: DistributedDem::adopt.)
        std::fill(m_neighbors.history.begin(), m_neighbors.history.end(), TangentialHistory{});
        for (NeighborList::WallEntries& entries : m_neighbors.walls) {
            std::fill(entries.history.begin(), entries.history.end(), TangentialHistory{});
        }
    }
    if (m_exchange != nullptr) {
        // Particles of any material may arrive later: the one-material loop only where every
        // rank starts with material 0 alone.
        m_one_material = m_exchange->globalMax(m_one_material ? 0.0 : 1.0) == 0.0;
    }
    refresh();
}

void DemSolver::refresh() {
    rebuildNeighbors();
    forcePass(false, false);
}

void DemSolver::rebuildNeighbors() {
    const std::size_t interval = m_settings.sort_interval;
    // A distributed run orders its particles itself (along the curve at each redistribution).
    if (interval > 0 && m_parallel && m_exchange == nullptr &&
        m_neighbors.builds() % interval == 0) {
        sortParticles();
    }
    double skin = m_settings.skin;
    if (m_settings.max_skin > skin) {
        const std::size_t n = m_particles.localCount();
        const Vec3* __restrict v = m_particles.velocity.data();
        double max_speed2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_speed2) if (m_parallel)
        for (std::size_t i = 0; i < n; ++i) {
            max_speed2 = std::max(max_speed2, norm2(v[i]));
        }
        if (m_exchange != nullptr) {
            max_speed2 = m_exchange->globalMax(max_speed2); // one skin on every rank
        }
        skin = std::clamp(2.0 * std::sqrt(max_speed2) * m_settings.dt * kListSteps, skin,
                          m_settings.max_skin);
    }
    if (m_exchange != nullptr) {
        m_exchange->redistribute(m_particles, m_neighbors, skin, m_list_reach);
        m_neighbors.build(m_particles, m_walls, skin, m_list_reach);
        m_exchange->restoreHistories(m_particles, m_neighbors);
    } else {
        m_neighbors.build(m_particles, m_walls, skin, m_list_reach);
    }
    m_reach_pending = false;
    m_partner_order_stale = true;
}

void DemSolver::setListReach(double reach) {
    if (!(reach >= 0.0) || !std::isfinite(reach)) {
        throw Error(fmt::format("DEM: the list's reach must be finite and >= 0, not {}", reach));
    }
    if (reach != m_list_reach) {
        m_list_reach = reach;
        m_reach_pending = true;
    }
}

namespace {

/// Blocks order's stand-in for finishBlock's exact sums: adds nothing, costs nothing.
struct NoSum {
    void add(double) noexcept {}
    void add(const Vec3&) noexcept {}
};

/// Hints the cache to fetch element `k` of `array` for writing (an index past the end is
/// harmless: a prefetch never faults).
template <class T>
void prefetchForWrite(const T* array, std::size_t k) noexcept {
    // The address is made as an integer: as a pointer past the array it would be undefined.
    const auto address = reinterpret_cast<std::uintptr_t>(array) + k * sizeof(T);
    // NOLINTNEXTLINE(performance-no-int-to-ptr)
    __builtin_prefetch(reinterpret_cast<const void*>(address), 1, 3);
}

/// Hints the cache to load elements [begin, end) of `array` (clamped to its size), one line at
/// a time.
template <class T>
void prefetchRange(const std::vector<T>& array, std::size_t begin, std::size_t end) noexcept {
    constexpr std::uintptr_t kLine = 64;
    end = std::min(end, array.size());
    if (begin >= end) {
        return;
    }
    const auto last = reinterpret_cast<std::uintptr_t>(array.data() + end);
    for (auto line = reinterpret_cast<std::uintptr_t>(array.data() + begin) & ~(kLine - 1);
         line < last; line += kLine) {
        // A line's start may lie before the array; as an integer it is no pointer out of bounds.
        // NOLINTNEXTLINE(performance-no-int-to-ptr)
        __builtin_prefetch(reinterpret_cast<const void*>(line), 0, 3);
    }
}

/// The row (particle i) of each of a chunk's entries without a branch per entry: count at each
/// entry the rows that end there (one loop over the chunk's rows), then a running sum. Returns
/// the row of the chunk's last entry.
[[gnu::always_inline]] inline std::uint32_t chunkOwners(const std::uint32_t* __restrict row_start,
                                                        std::uint32_t e0, std::uint32_t count,
                                                        std::uint32_t first_row,
                                                        std::uint32_t* __restrict row_ends,
                                                        std::uint32_t* __restrict owner) noexcept {
    std::fill(row_ends, row_ends + count, 0u);
    const std::uint32_t e1 = e0 + count;
    std::uint32_t last_row = first_row;
    while (row_start[last_row + 1] < e1) {
        ++row_ends[row_start[last_row + 1] - e0];
        ++last_row;
    }
    for (std::uint32_t c = 0, row = first_row; c < count; ++c) {
        row += row_ends[c];
        owner[c] = row;
    }
    return last_row;
}

/// One chunk of a block's entries after the pair loop: its outputs, component by component.
struct Chunk {
    std::uint32_t e0;    ///< its first entry
    std::uint32_t count; ///< entries in it
    const std::uint32_t* owner;
    const std::uint32_t* neighbor; ///< the list's j of each entry (from e0)
    const double* force[3];
    const double* axis[3];
    const double* conductance;

    Vec3 forceAt(std::uint32_t c) const noexcept { return {force[0][c], force[1][c], force[2][c]}; }
    Vec3 axisAt(std::uint32_t c) const noexcept { return {axis[0][c], axis[1][c], axis[2][c]}; }
};

/// Where a block's entries are added: its particles' sums, and, for an entry whose j lies in a
/// later block, the block's next cross slot (force and i; its conductance with heat).
struct BlockSums {
    Vec3* force;
    Vec3* axis; ///< sum of n x F_t until finishBlock
    double* heat;
    float* conductance;
    Vec3* cross_force;
    std::uint32_t* cross_source;
    double* cross_conductance;
    std::size_t end;    ///< the particle after the block's last
    std::uint32_t slot; ///< the block's next cross slot

    /// j's side of an entry: straight into the block's particle, or the entry into the next
    /// slot. A branch, although a quarter of the entries cross at 100 000 spheres: writing every
    /// entry to the slot and sending the j-side sums of cross entries to a sink instead (no
    /// branch on the entry) was slower, with fewer registers for the loop.
    template <bool kHeat>
    [[gnu::always_inline]] void addToJ(std::uint32_t r, std::uint32_t j, const Vec3& f,
                                       const Vec3& a, double k, double flow) noexcept {
        if (j < end) {
            force[j] -= f;
            axis[j] += a;
            if constexpr (kHeat) {
                heat[j] -= flow;
                conductance[j] += static_cast<float>(k);
            }
        } else {
            cross_force[slot] = f;
            cross_source[slot] = r;
            if constexpr (kHeat) {
                cross_conductance[slot] = k;
            }
            ++slot;
        }
    }
};

/// A chunk's sums in entry order, i's side too into the particle, entry by entry: no loop per
/// row, whose exit (rows of 0-7 entries) mispredicts about once a row and, on a bed larger than
/// the cache, throws away the neighbours' loads in flight (see DemSettings). `history`, when
/// not null: the next chunk's contact history is hinted one entry at a time, spread out so the
/// hints never wait for the line fill buffers as a burst at the chunk's start did.
template <bool kHeat>
[[gnu::always_inline]] inline void
addChunkFlat(const Chunk& chunk, BlockSums& sums, const double* __restrict temperature,
             const TangentialHistory* history, std::size_t chunk_size) noexcept {
    Vec3* __restrict force_sum = sums.force;
    Vec3* __restrict axis_sum = sums.axis;
    double* __restrict heat_sum = sums.heat;
    float* __restrict conductance_sum = sums.conductance;
    for (std::uint32_t c = 0; c < chunk.count; ++c) {
        if (history != nullptr) {
            prefetchForWrite(history, chunk.e0 + c + chunk_size);
        }
        const std::uint32_t r = chunk.owner[c];
        const std::uint32_t j = chunk.neighbor[c];
        const Vec3 f = chunk.forceAt(c);
        const Vec3 axis = chunk.axisAt(c);
        force_sum[r] += f;
        axis_sum[r] += axis;
        double k = 0.0;
        double flow = 0.0;
        if constexpr (kHeat) {
            k = chunk.conductance[c];
            flow = k * (temperature[j] - temperature[r]); // into i
            heat_sum[r] += flow;
            conductance_sum[r] += static_cast<float>(k);
        }
        sums.addToJ<kHeat>(r, j, f, axis, k, flow);
    }
}

/// A chunk's sums in entry order, row by row, i's sums in registers, added to the particle at
/// the row's end. `row_start`: the list's rows; `first_row`: the row of the chunk's first entry.
template <bool kHeat>
[[gnu::always_inline]] inline void
addChunkByRows(const Chunk& chunk, BlockSums& sums, const double* __restrict temperature,
               const TangentialHistory* history, std::size_t chunk_size,
               const std::uint32_t* __restrict row_start, std::uint32_t first_row) noexcept {
    for (std::uint32_t r = first_row, c = 0; c < chunk.count; ++r) {
        const std::uint32_t row_end = std::min(row_start[r + 1] - chunk.e0, chunk.count);
        Vec3 force_i;
        Vec3 axis_i;
        double heat_i = 0.0;
        double conductance_i = 0.0;
        const double temperature_i = kHeat ? temperature[r] : 0.0;
        for (; c < row_end; ++c) {
            if (history != nullptr) {
                prefetchForWrite(history, chunk.e0 + c + chunk_size); // as in addChunkFlat
            }
            const std::uint32_t j = chunk.neighbor[c];
            const Vec3 f = chunk.forceAt(c);
            const Vec3 axis = chunk.axisAt(c);
            force_i += f;
            axis_i += axis;
            double k = 0.0;
            double flow = 0.0;
            if constexpr (kHeat) {
                k = chunk.conductance[c];
                flow = k * (temperature[j] - temperature_i); // into i
                heat_i += flow;
                conductance_i += k;
            }
            sums.addToJ<kHeat>(r, j, f, axis, k, flow);
        }
        sums.force[r] += force_i;
        sums.axis[r] += axis_i;
        if constexpr (kHeat) {
            sums.heat[r] += heat_i;
            sums.conductance[r] += static_cast<float>(conductance_i);
        }
    }
}

/// The gap paths of each of a chunk's entries (touching or not) added to the solid conductance
/// the pair loop wrote: the gas lens (ConductanceGraph's gas term, with the gap as it computes
/// it), then radiation (CoupledRadiation), the gap computed once for both.
void addGapPaths(const ContactConduction& conduction, const Particles& p,
                 const std::uint32_t* __restrict owner, const std::uint32_t* __restrict neighbor,
                 std::uint32_t count, double* __restrict conductance) noexcept {
    const GasConductance* gas = conduction.gas();
    const RadiationExchange* radiation = conduction.radiation();
    for (std::uint32_t c = 0; c < count; ++c) {
        const std::uint32_t i = owner[c];
        const std::uint32_t j = neighbor[c];
        const double ri = p.radius[i];
        const double rj = p.radius[j];
        const double overlap = ri + rj - norm(p.position[i] - p.position[j]);
        if (gas != nullptr) {
            const double mean = 0.5 * (p.temperature[i] + p.temperature[j]);
            conductance[c] += gas->pair(ri, rj, conduction.conductivityAt(p.material[i], mean),
                                        conduction.conductivityAt(p.material[j], mean), -overlap);
        }
        if (radiation != nullptr) {
            conductance[c] += radiation->pairAt(ri, rj, conduction.emissivity(p.material[i]),
                                                conduction.emissivity(p.material[j]), -overlap,
                                                p.temperature[i], p.temperature[j]);
        }
    }
}

/// The solid conductances the pair loop wrote (with each material's reference kappa) scaled to
/// the kappa(T) of the pair's mean temperature: ContactConduction::pairScale.
void scaleToTemperature(const ContactConduction& conduction, const Particles& p,
                        const std::uint32_t* __restrict owner,
                        const std::uint32_t* __restrict neighbor, std::uint32_t count,
                        double* __restrict conductance) noexcept {
    for (std::uint32_t c = 0; c < count; ++c) {
        const std::uint32_t i = owner[c];
        const std::uint32_t j = neighbor[c];
        const double mean = 0.5 * (p.temperature[i] + p.temperature[j]);
        conductance[c] *= conduction.pairScale(p.material[i], p.material[j], mean);
    }
}

} // namespace

void DemSolver::sortParticles() {
    Particles& p = m_particles;
    const std::size_t n = p.localCount();
    if (n < 2 || n != p.size()) {
        return; // ghosts (none yet) would need their owners' order
    }
    // Cells of the neighbour grid's size: a cell and the next along the curve are neighbours'
    // neighbours, so a row's j and i's incoming entries sit close in memory.
    double max_radius = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        max_radius = std::max(max_radius, p.radius[i]);
    }
    const std::vector<std::uint32_t> order =
        mortonOrder({p.position.data(), n}, 2.0 * max_radius + m_settings.skin);
    bool identity = true;
    for (std::uint32_t k = 0; k < n; ++k) {
        identity = identity && order[k] == k;
    }
    if (identity) {
        return;
    }
    p.permute(order);
    m_neighbors.permute(order);
    m_partner_order_stale = true;
    ++m_renumberings;
}

void DemSolver::step() {
    const double dt = m_settings.dt;
    const double half_dt = 0.5 * dt;
    const std::size_t n = m_particles.localCount();
    auto& x = m_particles.position;
    const auto& v = m_particles.velocity;
    // Half kick, drift and the fastest particle's step, in one pass. Each thread takes the
    // particles of its share of the last contact pass, which its cache holds (all but the few
    // blocks another thread helped with; the list is the same until the rebuild below); shares
    // from an older list fall back to equal parts.
    const PairBlocks& blocks = m_neighbors.blocks();
    const bool shares_fit = !m_share_start.empty() && m_share_start.back() == blocks.count() &&
                            blocks.firstParticle(blocks.count()) == n;
    const std::size_t shares = shares_fit ? m_share_start.size() - 1 : 0;
    double max_speed2 = 0.0;
#pragma omp parallel reduction(max : max_speed2) if (m_parallel)
    {
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const auto drift = [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                kickOne(i, half_dt);
                x[i] += v[i] * dt;
                max_speed2 = std::max(max_speed2, norm2(v[i]));
            }
        };
        if (shares > 0) {
            for (std::size_t share = t; share < shares; share += team) {
                drift(blocks.firstParticle(m_share_start[share]),
                      blocks.firstParticle(m_share_start[share + 1]));
            }
        } else {
            drift(n * t / team, n * (t + 1) / team);
        }
    }
    m_walls.move(dt);
    m_time += dt;
    ++m_steps;
    m_neighbors.addStep(std::sqrt(max_speed2) * dt);
    bool rebuild = m_reach_pending || m_neighbors.needsRebuild(m_particles.size(), m_walls);
    if (m_exchange != nullptr) {
        // All ranks rebuild together when any must: each bounds its own particles' moves, so a
        // pair of a local particle and a ghost stays covered (each moved < skin/2).
        rebuild = m_exchange->globalMax(rebuild ? 1.0 : 0.0) > 0.0;
        if (!rebuild) {
            m_exchange->updateGhosts(m_particles);
        }
    }
    if (rebuild) {
        rebuildNeighbors();
    }
    forcePass(true, m_conduction && m_steps % m_conduction->everyNSteps() == 0);
    if (m_after_step) {
        m_after_step();
    }
}

void DemSolver::enableConduction(ContactConduction conduction) {
    if (conduction.walls().size() != m_walls.size()) {
        throw Error(fmt::format("conduction in the contact pass: thermal conditions for {} walls, "
                                "but the solver has {}",
                                conduction.walls().size(), m_walls.size()));
    }
    if (conduction.materialCount() != m_materials.size()) {
        throw Error(fmt::format("conduction in the contact pass: coefficients for {} materials, "
                                "but the solver has {}",
                                conduction.materialCount(), m_materials.size()));
    }
    m_conduction.emplace(std::move(conduction));
    if (m_conduction->gas() != nullptr || m_conduction->radiation() != nullptr) {
        const std::span<const double> local(m_particles.radius.data(), m_particles.localCount());
        const auto largest = std::max_element(local.begin(), local.end());
        // Over every rank of a distributed run: one reach, one list rule for every pair.
        setListReach(
            m_conduction->listReach(maxOverRanks(largest == local.end() ? 0.0 : *largest)));
    }
}

void DemSolver::prepareForcePass(bool heat) {
    const NeighborList& list = m_neighbors;
    const PairBlocks& blocks = list.blocks();
    m_cross_force.resize(blocks.slots());
    m_cross_source.resize(blocks.slots());
    m_block_wall_force.resize(blocks.count() * m_walls.size());
    if (heat) {
        m_cross_conductance.resize(blocks.slots());
        m_conductance_sum.resize(m_particles.size());
        m_block_wall_heat.resize(blocks.count() * m_walls.size());
    }
    if (m_settings.sum_order == SumOrder::identity) {
        const std::size_t entries = list.pairEntries();
        for (std::size_t c = 0; c < 3; ++c) {
            m_entry_force[c].resize(entries);
            m_entry_axis[c].resize(entries);
        }
        m_entry_conductance.resize(heat ? entries : m_entry_conductance.size());
        m_block_wall_exact_force.resize(blocks.count() * m_walls.size());
        m_block_wall_exact_heat.resize(heat ? m_block_wall_exact_force.size() : 0);
        if (std::exchange(m_partner_order_stale, false)) {
            m_partner_order.build(list.row_start, list.neighbor, m_particles.id);
        }
    }
}

void DemSolver::forcePass(bool kick, bool heat) {
    Particles& p = m_particles;
    const NeighborList& list = m_neighbors;
    const PairBlocks& blocks = list.blocks();
    const std::size_t n = p.size();
    const double dt = m_settings.dt;
    prepareForcePass(heat);
    const bool identity = m_settings.sum_order == SumOrder::identity;
    const double heat_dt = heat ? static_cast<double>(m_conduction->everyNSteps()) * dt : 0.0;
    const std::size_t threads = m_parallel ? static_cast<std::size_t>(omp_get_max_threads()) : 1;
    m_thread_heat_ratio.assign(threads, 0.0);
    m_share_start.resize(threads + 1);
    for (std::size_t t = 0; t <= threads; ++t) {
        m_share_start[t] = firstBlockOfShare(t, threads);
    }
    // One thread finishes each block (slots, walls, kick) right after its pairs, while its
    // particles are in cache: every block reaching into it comes before it. Several threads
    // finish after a barrier: finishing early would have to leave out the blocks that another
    // share's pairs still read (4 of the 7500-sphere bed's 15 blocks on 2 threads), which
    // unbalances the threads (both measured: docs/performance.md, "What was tried").
    const bool finish_early = threads == 1;
    // Several threads each take their share's blocks in order and then help with the last
    // blocks of the share with the most left, in both phases: the shares are equal in entries,
    // but a share's pairs and its finish cost differently (the 7500 bed's first half has more
    // pairs to do, its second more slots to take in), and cores shared with other work do not run
    // at the same speed from one minute to the next. Which thread does a block changes nothing in
    // the result: a block's pairs write only its particles' sums and its slots, its finish only
    // its particles.
    if (!finish_early) {
        if (m_block_ranges.size() != 2 * threads) {
            m_block_ranges = std::vector<BlockRange>(2 * threads);
        }
        for (std::size_t t = 0; t < threads; ++t) {
            const auto front = static_cast<std::uint32_t>(m_share_start[t]);
            const auto back = static_cast<std::uint32_t>(m_share_start[t + 1]);
            m_block_ranges[t].reset(front, back);
            m_block_ranges[threads + t].reset(front, back);
        }
    }
#pragma omp parallel num_threads(threads) if (m_parallel)
    {
        // A smaller team than planned (a nested region) takes the shares in turn.
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        double& heat_ratio = m_thread_heat_ratio[t];
        // This thread's blocks, share by share.
        const auto for_my_blocks = [&](const auto& visit) {
            for (std::size_t share = t; share < threads; share += team) {
                for (std::size_t b = m_share_start[share]; b < m_share_start[share + 1]; ++b) {
                    visit(b);
                }
            }
        };
        // This thread's shares from the front, then the others' from the back.
        const auto share_out = [&](BlockRange* ranges, const auto& visit) {
            std::uint32_t b = 0;
            for (std::size_t share = t; share < threads; share += team) {
                while (ranges[share].takeFront(b)) {
                    visit(b);
                }
            }
            for (;;) {
                BlockRange* most = nullptr;
                std::uint32_t most_left = 0;
                for (std::size_t share = 0; share < threads; ++share) {
                    const std::uint32_t left = ranges[share].left();
                    if (left > most_left) {
                        most_left = left;
                        most = &ranges[share];
                    }
                }
                if (most == nullptr) {
                    break;
                }
                if (most->takeBack(b)) {
                    visit(b);
                }
            }
        };
        const bool flat = n >= m_settings.flat_scatter_from;
        const auto pairs = [&](std::size_t b) {
            if (identity) {
                heat ? pairBlock<true, false, true>(b) : pairBlock<false, false, true>(b);
            } else if (flat) {
                heat ? pairBlock<true, true, false>(b) : pairBlock<false, true, false>(b);
            } else {
                heat ? pairBlock<true, false, false>(b) : pairBlock<false, false, false>(b);
            }
        };
        const auto finish = [&](std::size_t b) {
            if (identity) {
                heat ? finishBlock<true, true>(b, kick, heat_ratio)
                     : finishBlock<false, true>(b, kick, heat_ratio);
            } else {
                heat ? finishBlock<true, false>(b, kick, heat_ratio)
                     : finishBlock<false, false>(b, kick, heat_ratio);
            }
        };
        if (finish_early) {
            for_my_blocks([&](std::size_t b) {
                pairs(b);
                finish(b);
            });
        } else {
            share_out(m_block_ranges.data(), pairs);
#pragma omp barrier
            share_out(m_block_ranges.data() + threads, finish);
        }
        if (heat) {
            // Neighbours' temperatures were read above: update only when all threads are done.
#pragma omp barrier
            const double ratio =
                *std::max_element(m_thread_heat_ratio.begin(), m_thread_heat_ratio.end());
            if (ratio <= 1.0) {
                double* __restrict temperature = p.temperature.data();
                const double* __restrict heat_flow = p.heat_flow.data();
                // A ghost's flow holds only this rank's pairs: its owner advances it.
                const std::size_t local = p.localCount();
                if (p.variableHeatCapacity()) {
                    // Through the enthalpy (HeatBalance's heatThroughEnthalpy, per block); an
                    // enthalpy without a temperature leaves a NaN for the health check.
                    for_my_blocks([&](std::size_t b) {
                        const std::size_t end = std::min(blocks.endParticle(b), local);
                        for (std::size_t i = blocks.firstParticle(b); i < end; ++i) {
                            temperature[i] = p.heatedTemperature(i, heat_dt * heat_flow[i]);
                        }
                    });
                } else {
                    for_my_blocks([&](std::size_t b) {
                        const std::size_t end = std::min(blocks.endParticle(b), local);
                        for (std::size_t i = blocks.firstParticle(b); i < end; ++i) {
                            temperature[i] += heat_dt * heat_flow[i] / p.heatCapacityOf(i);
                        }
                    });
                }
            }
        }
    }

    sumWallTotals(heat);
    if (heat) {
        finishHeatStep(heat_dt,
                       *std::max_element(m_thread_heat_ratio.begin(), m_thread_heat_ratio.end()));
    }
}

void DemSolver::sumWallTotals(bool heat) {
    const std::size_t blocks = m_neighbors.blocks().count();
    const std::size_t walls = m_walls.size();
    if (m_settings.sum_order == SumOrder::blocks) {
        // In block order, then over the ranks in rank order.
        for (std::size_t w = 0; w < walls; ++w) {
            Vec3 wall_force;
            for (std::size_t b = 0; b < blocks; ++b) {
                wall_force -= m_block_wall_force[b * walls + w];
            }
            m_walls.walls[w].force = wall_force;
        }
        if (m_exchange != nullptr) {
            m_exchange->sumWallForces(m_walls);
        }
        if (heat) {
            m_wall_heat_flow.assign(walls, 0.0);
            for (std::size_t w = 0; w < walls; ++w) {
                for (std::size_t b = 0; b < blocks; ++b) {
                    m_wall_heat_flow[w] += m_block_wall_heat[b * walls + w];
                }
            }
        }
        return;
    }
    // Exact over the blocks and the ranks: integer sums, in any order.
    std::vector<ExactVec3> force(walls);
    std::vector<ExactSum> flow(heat ? walls : 0);
    for (std::size_t w = 0; w < walls; ++w) {
        for (std::size_t b = 0; b < blocks; ++b) {
            force[w].merge(m_block_wall_exact_force[b * walls + w]);
            if (heat) {
                flow[w].merge(m_block_wall_exact_heat[b * walls + w]);
            }
        }
    }
    if (m_exchange != nullptr) {
        std::vector<ExactSum*> sums;
        for (ExactVec3& f : force) {
            sums.insert(sums.end(), {&f.x, &f.y, &f.z});
        }
        for (ExactSum& q : flow) {
            sums.push_back(&q); // the coupled heat books: exact over the ranks too
        }
        m_exchange->sumExactly(sums);
    }
    for (std::size_t w = 0; w < walls; ++w) {
        m_walls.walls[w].force = Vec3{} - force[w].value(); // +0 where no contact, as above
    }
    if (heat) {
        m_wall_heat_flow.resize(walls);
        for (std::size_t w = 0; w < walls; ++w) {
            m_wall_heat_flow[w] = flow[w].value();
        }
    }
}

std::size_t DemSolver::firstBlockOfShare(std::size_t t, std::size_t threads) const noexcept {
    const PairBlocks& blocks = m_neighbors.blocks();
    const std::size_t count = blocks.count();
    if (t >= threads) {
        return count;
    }
    const std::vector<std::uint32_t>& row_start = m_neighbors.row_start;
    const std::size_t share = m_neighbors.pairEntries() * t / threads;
    std::size_t b = 0;
    while (b < count && row_start[blocks.firstParticle(b)] < share) {
        ++b;
    }
    return b;
}

template <bool kHeat, bool kFlat, bool kIdentity>
void DemSolver::pairBlock(std::size_t b) noexcept {
    Particles& p = m_particles;
    NeighborList& list = m_neighbors;
    const PairBlocks& blocks = list.blocks();
    const std::size_t first = blocks.firstParticle(b);
    const std::size_t end = blocks.endParticle(b);
    const std::uint32_t* __restrict row_start = list.row_start.data();
    const std::uint32_t* __restrict neighbor = list.neighbor.data();
    BlockSums sums{p.force.data(),
                   p.torque.data(),
                   p.heat_flow.data(),
                   m_conductance_sum.data(),
                   m_cross_force.data(),
                   m_cross_source.data(),
                   m_cross_conductance.data(),
                   end,
                   blocks.firstSlot(b)};
    for (std::size_t i = first; i < end && !kIdentity; ++i) {
        sums.force[i] = Vec3{};
        sums.axis[i] = Vec3{};
        if constexpr (kHeat) {
            sums.heat[i] = 0.0;
            sums.conductance[i] = 0.0f;
        }
    }

    // The pair loop runs on chunks of entries into arrays that stay in L1, then the chunk is
    // added in entry order: the vectorised loop, without a force array the size of the list.
    constexpr std::size_t kChunk = 256;
    std::uint32_t chunk_owner[kChunk];
    std::uint32_t chunk_row_ends[kChunk];
    // Component by component, so the vectorised loop stores eight entries' x at once.
    alignas(64) double chunk_force[3][kChunk];
    alignas(64) double chunk_axis[3][kChunk];
    double chunk_conductance[kChunk];
    PairForceArrays arrays{p.position.data(),
                           p.velocity.data(),
                           p.angular_velocity.data(),
                           p.radius.data(),
                           p.densities().data(),
                           p.material.data(),
                           neighbor,
                           list.history.data(),
                           chunk_owner,
                           {chunk_force[0], chunk_force[1], chunk_force[2]},
                           {chunk_axis[0], chunk_axis[1], chunk_axis[2]}};
    PairConductionArrays conduction;
    if constexpr (kHeat) {
        conduction = {m_conduction->radiusFactor(), m_conduction->pairCoefficients(),
                      m_conduction->materialCount(), chunk_conductance};
    }
    // SumOrder::identity: the loop writes each chunk's terms straight into the entry arrays.
    const auto into_entries = [&](std::uint32_t e0) {
        arrays.force = {m_entry_force[0].data() + e0, m_entry_force[1].data() + e0,
                        m_entry_force[2].data() + e0};
        arrays.axis = {m_entry_axis[0].data() + e0, m_entry_axis[1].data() + e0,
                       m_entry_axis[2].data() + e0};
        if constexpr (kHeat) {
            conduction.conductance = m_entry_conductance.data() + e0;
        }
    };
    const double dt = m_settings.dt;
    const bool prefetch = p.size() >= kPrefetchFromParticles;
    // The history is only hinted at while adding, and only on beds that prefetch.
    const TangentialHistory* history_hint = prefetch ? arrays.history : nullptr;
    const std::uint32_t entries_end = row_start[end];
    // The row of the chunk's first entry (rows may be empty, and a row may span two chunks).
    auto first_row = static_cast<std::uint32_t>(first);
    for (std::uint32_t e0 = row_start[first]; e0 < entries_end; e0 += kChunk) {
        const auto count =
            static_cast<std::uint32_t>(std::min<std::size_t>(kChunk, entries_end - e0));
        while (row_start[first_row + 1] <= e0) {
            ++first_row;
        }
        const std::uint32_t last_row =
            chunkOwners(row_start, e0, count, first_row, chunk_row_ends, chunk_owner);
        if (prefetch) {
            // The particles the next chunk's rows will be the first to read as neighbours j
            // (reach() rows on): on a bed larger than the cache the hardware prefetcher, which
            // follows the row streams, fetches them too late.
            const std::size_t ahead = last_row + blocks.reach();
            const std::size_t ahead_end = ahead + (last_row - first_row) + 1;
            prefetchRange(p.position, ahead, ahead_end);
            prefetchRange(p.velocity, ahead, ahead_end);
            prefetchRange(p.angular_velocity, ahead, ahead_end);
            prefetchRange(p.radius, ahead, ahead_end);
            if constexpr (kHeat) {
                prefetchRange(p.temperature, ahead, ahead_end);
            }
        }
        if constexpr (kIdentity) {
            into_entries(e0);
        }
        pairForces(arrays, conduction, m_table, dt, e0, count, m_one_material);
        if constexpr (kHeat) {
            if (m_conduction->variesWithTemperature()) {
                scaleToTemperature(*m_conduction, p, chunk_owner, neighbor + e0, count,
                                   conduction.conductance);
            }
            if (m_conduction->gas() != nullptr || m_conduction->radiation() != nullptr) {
                addGapPaths(*m_conduction, p, chunk_owner, neighbor + e0, count,
                            conduction.conductance);
            }
        }
        if constexpr (kIdentity) {
            continue; // summed by sumByPartner
        }
        const Chunk chunk{e0,
                          count,
                          chunk_owner,
                          neighbor + e0,
                          {chunk_force[0], chunk_force[1], chunk_force[2]},
                          {chunk_axis[0], chunk_axis[1], chunk_axis[2]},
                          chunk_conductance};
        if constexpr (kFlat) {
            addChunkFlat<kHeat>(chunk, sums, p.temperature.data(), history_hint, kChunk);
        } else {
            addChunkByRows<kHeat>(chunk, sums, p.temperature.data(), history_hint, kChunk,
                                  row_start, first_row);
        }
    }
}

template <bool kHeat>
void DemSolver::sumByPartner(std::size_t begin, std::size_t end) noexcept {
    Particles& p = m_particles;
    const std::uint32_t* __restrict items = m_partner_order.items().data();
    const std::uint32_t* __restrict partners = m_partner_order.partners().data();
    const double* __restrict force[3] = {m_entry_force[0].data(), m_entry_force[1].data(),
                                         m_entry_force[2].data()};
    const double* __restrict axis[3] = {m_entry_axis[0].data(), m_entry_axis[1].data(),
                                        m_entry_axis[2].data()};
    const double* __restrict conductance = m_entry_conductance.data();
    const double* __restrict temperature = p.temperature.data();
    for (std::size_t i = begin; i < end; ++i) {
        // From +0: a pair apart wrote +0 (PairForceKernelEntry), and x + (+-0) = x for every x
        // a sum from +0 can reach, so pairs listed or not, touching or not, change nothing.
        Vec3 force_i;
        Vec3 axis_i;
        double heat_i = 0.0;
        double conductance_i = 0.0;
        for (std::uint32_t k = m_partner_order.start(i); k < m_partner_order.start(i + 1); ++k) {
            const std::uint32_t e = items[k] / 2;
            const Vec3 f{force[0][e], force[1][e], force[2][e]};
            // The entry's force is on its i; j feels minus it. The axis n x F_t is the same for
            // both (both factors change sign).
            if (items[k] % 2 == 0) {
                force_i += f;
            } else {
                force_i -= f;
            }
            axis_i += Vec3{axis[0][e], axis[1][e], axis[2][e]};
            if constexpr (kHeat) {
                heat_i += conductance[e] * (temperature[partners[k]] - temperature[i]);
                conductance_i += conductance[e];
            }
        }
        p.force[i] = force_i;
        p.torque[i] = axis_i;
        if constexpr (kHeat) {
            p.heat_flow[i] = heat_i;
            m_conductance_sum[i] = static_cast<float>(conductance_i);
        }
    }
}

template <bool kHeat>
void DemSolver::addCrossSlots(std::size_t b) noexcept {
    Particles& p = m_particles;
    const PairBlocks& blocks = m_neighbors.blocks();
    const double* __restrict temperature = p.temperature.data();
    Vec3* __restrict force_out = p.force.data();
    Vec3* __restrict torque_out = p.torque.data();
    double* __restrict heat_out = p.heat_flow.data();
    float* __restrict conductance_out = m_conductance_sum.data();
    // The cross entries aimed at the block, in slot order (j is the entry's second particle).
    // n x F_t = n x F (n x n = 0), n from the positions: the torque axis costs a square root
    // here instead of 24 bytes per slot.
    const std::uint32_t* __restrict incoming = blocks.incomingSlots().data();
    const std::uint32_t* __restrict target = blocks.slotTarget().data();
    const Vec3* __restrict position = p.position.data();
    const Vec3* __restrict cross_force = m_cross_force.data();
    const std::uint32_t* __restrict cross_source = m_cross_source.data();
    const double* __restrict cross_conductance = m_cross_conductance.data();
    for (std::uint32_t k = blocks.incomingBegin(b); k < blocks.incomingBegin(b + 1); ++k) {
        const std::uint32_t s = incoming[k];
        const std::uint32_t i = cross_source[s];
        const std::uint32_t j = target[s];
        const Vec3 d = position[i] - position[j];
        const Vec3 normal = d * (1.0 / std::sqrt(norm2(d)));
        force_out[j] -= cross_force[s];
        torque_out[j] += cross(normal, cross_force[s]);
        if constexpr (kHeat) {
            heat_out[j] += cross_conductance[s] * (temperature[i] - temperature[j]);
            conductance_out[j] += static_cast<float>(cross_conductance[s]);
        }
    }
}

template <bool kHeat, bool kIdentity>
void DemSolver::finishBlock(std::size_t b, bool kick, double& heat_ratio) noexcept {
    Particles& p = m_particles;
    NeighborList& list = m_neighbors;
    const PairBlocks& blocks = list.blocks();
    const double dt = m_settings.dt;
    const double* __restrict radius = p.radius.data();
    const double* __restrict temperature = p.temperature.data();
    const double* __restrict source = p.heat_source.data();
    Vec3* __restrict force_out = p.force.data();
    Vec3* __restrict torque_out = p.torque.data();
    double* __restrict heat_out = p.heat_flow.data();
    float* __restrict conductance_out = m_conductance_sum.data();

    if constexpr (!kIdentity) {
        addCrossSlots<kHeat>(b);
    }
    const std::size_t begin = blocks.firstParticle(b);
    const std::size_t end = blocks.endParticle(b);
    if constexpr (kIdentity) {
        sumByPartner<kHeat>(begin, end);
    }
    for (std::size_t i = begin; i < end; ++i) {
        torque_out[i] = torque_out[i] * (-radius[i]);
        if constexpr (kHeat) {
            heat_out[i] += source[i];
        }
    }

    // Then the walls, in wall order. Each wall's entries are ascending by particle, so the
    // block's particles are one run of them.
    const std::size_t wall_count = m_walls.size();
    for (std::size_t w = 0; w < wall_count; ++w) {
        const Wall& wall = m_walls.walls[w];
        NeighborList::WallEntries& entries = list.walls[w];
        const auto first =
            std::lower_bound(entries.particle.begin(), entries.particle.end(), begin);
        const auto last = std::lower_bound(first, entries.particle.end(), end);
        const WallThermalCondition condition =
            kHeat ? m_conduction->walls()[w] : WallThermalCondition::adiabatic();
        // The gas lens and radiation of an isothermal wall, touching or not (ContactConduction);
        // neither in vacuum without emissivity.
        const GasConductance* wall_gas =
            kHeat && condition.isothermal ? m_conduction->gas() : nullptr;
        const bool wall_radiates =
            kHeat && condition.isothermal && m_conduction->radiation() != nullptr;
        const bool wall_gap = wall_gas != nullptr || wall_radiates;
        const auto gap_wall = [&](std::uint32_t i, double ri, double overlap) noexcept {
            double k = 0.0;
            if (wall_gas != nullptr) {
                const double mean = 0.5 * (temperature[i] + condition.temperature);
                k = wall_gas->wall(ri, m_conduction->conductivityAt(p.material[i], mean), -overlap);
            }
            if (wall_radiates) {
                k += wallRadiation(*m_conduction, p, i, overlap, condition.temperature);
            }
            return k;
        };
        Vec3 block_force;
        double block_heat = 0.0;
        // SumOrder::identity: the same parts, exact (ExactSum); nothing to clear in blocks order.
        std::conditional_t<kIdentity, ExactVec3, NoSum> exact_force;
        std::conditional_t<kIdentity, ExactSum, NoSum> exact_heat;
        // The shape's contact geometry, dispatched once per wall and block. Inlined by force:
        // out of line, the loop reaches the arrays through the closure and loses __restrict.
        std::visit(
            [&](const auto& shape) __attribute__((always_inline)) {
                for (auto it = first; it != last; ++it) {
                    const auto k = static_cast<std::size_t>(it - entries.particle.begin());
                    const std::uint32_t i = *it;
                    const double ri = radius[i];
                    const WallContactGeometry g = wallContact(shape, p.position[i], ri);
                    if (g.overlap <= 0.0) {
                        entries.history[k] = TangentialHistory{};
                        if constexpr (kHeat) {
                            if (wall_gap) {
                                const double k_gas = gap_wall(i, ri, g.overlap);
                                const double flow =
                                    k_gas * (condition.temperature - temperature[i]);
                                conductance_out[i] += static_cast<float>(k_gas);
                                heat_out[i] += flow;
                                block_heat += flow;
                                exact_heat.add(flow);
                            }
                        }
                        continue;
                    }
                    const ContactKinematics kin{g.normal, g.overlap,
                                                contactVelocity(p.velocity[i], g.contact_velocity,
                                                                p.angular_velocity[i], Vec3{}, ri,
                                                                0.0, g.normal),
                                                ri, p.massOf(i)};
                    const ContactForce c =
                        hertzMindlin(m_table.constants(p.material[i], wall.material), kin,
                                     std::sqrt(ri * g.overlap), dt, entries.history[k]);
                    force_out[i] += c.force;
                    torque_out[i] -= cross(g.normal, c.tangential) * ri;
                    block_force += c.force;
                    exact_force.add(c.force);
                    if constexpr (kHeat) {
                        if (condition.isothermal) {
                            // A wall is a body of infinite radius: R* = R_i.
                            const double g_wall =
                                m_conduction->variesWithTemperature()
                                    ? m_conduction->wallCoefficientAt(
                                          p.material[i],
                                          0.5 * (temperature[i] + condition.temperature))
                                    : m_conduction->wallCoefficient(p.material[i]);
                            const double k_wall =
                                g_wall * std::sqrt(m_conduction->radiusFactor() * ri * g.overlap) +
                                (wall_gap ? gap_wall(i, ri, g.overlap) : 0.0);
                            const double flow = k_wall * (condition.temperature - temperature[i]);
                            conductance_out[i] += static_cast<float>(k_wall);
                            heat_out[i] += flow;
                            block_heat += flow;
                            exact_heat.add(flow);
                        }
                    }
                }
            },
            wall.shape);
        m_block_wall_force[b * wall_count + w] = block_force;
        if constexpr (kHeat) {
            m_block_wall_heat[b * wall_count + w] = block_heat;
        }
        if constexpr (kIdentity) {
            m_block_wall_exact_force[b * wall_count + w] = exact_force;
            if constexpr (kHeat) {
                m_block_wall_exact_heat[b * wall_count + w] = exact_heat;
            }
        }
    }

    if constexpr (kHeat) {
        const double heat_dt = static_cast<double>(m_conduction->everyNSteps()) * dt;
        for (std::size_t i = begin; i < end; ++i) {
            heat_ratio = std::max(heat_ratio, heat_dt * conductance_out[i] / p.heatCapacityOf(i));
        }
    }
    if (kick) {
        const std::size_t kick_end = std::min(end, p.localCount());
        for (std::size_t i = begin; i < kick_end; ++i) {
            kickOne(i, 0.5 * dt);
        }
    }
}

void DemSolver::finishHeatStep(double heat_dt, double heat_ratio) {
    const Particles& p = m_particles;
    heat_ratio = maxOverRanks(heat_ratio); // every rank stops, or none
    if (!(heat_ratio <= 1.0)) {
        throw Error(fmt::format(
            "explicit heat step in the contact pass: dt = {:.6g} s ({} mechanical steps) exceeds "
            "the stability bound min_i C_i / sum_j k_ij = {:.6g} s; conduct every fewer steps "
            "(heat.every_n_steps) or use an implicit heat solver",
            heat_dt, m_conduction->everyNSteps(), heat_dt / heat_ratio));
    }
    // The walls' flows are summed with their forces (sumWallTotals).
    double sources = 0.0;
    if (m_settings.sum_order == SumOrder::identity) {
        // Exact, over the ranks too (the walls' flows already are): the decomposition's bits.
        ExactSum exact;
        for (std::size_t i = 0; i < p.localCount(); ++i) {
            exact.add(p.heat_source[i]);
        }
        if (m_exchange != nullptr) {
            ExactSum* const mine[] = {&exact};
            m_exchange->sumExactly(mine);
        }
        sources = exact.value();
    } else {
        for (std::size_t i = 0; i < p.localCount(); ++i) {
            sources += p.heat_source[i];
        }
    }
    if (m_exchange != nullptr && m_settings.sum_order != SumOrder::identity) {
        // Each rank's part in rank order: the same books on every rank.
        m_wall_heat_flow.push_back(sources);
        m_exchange->sumInRankOrder(m_wall_heat_flow);
        sources = m_wall_heat_flow.back();
        m_wall_heat_flow.pop_back();
    }
    m_conduction->book(m_wall_heat_flow, sources, heat_dt);
}

namespace {

/// Calls pair(i, j, entry, overlap, normal from j to i) for every touching pair of the list and
/// wall(w, entry, i, geometry) for every touching wall contact, in PairContacts/WallContacts
/// order; with `gap_reach` > 0 also for those less than gap_reach * min(R_i, R_j) (a wall:
/// gap_reach * R_i) apart (DemSolver::contacts).
template <class Pair, class WallContact>
void forEachTouching(const Particles& p, const NeighborList& list, const Walls& walls,
                     const Pair& pair, const WallContact& wall, double gap_reach = 0.0) {
    for (std::uint32_t i = 0; i + 1 < list.row_start.size(); ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            const std::uint32_t j = list.neighbor[e];
            const Vec3 d = p.position[i] - p.position[j];
            const double distance = norm(d);
            const double overlap = p.radius[i] + p.radius[j] - distance;
            // -(0.0 * r) is -0.0: without a reach the test is overlap > 0.
            if (overlap > -(gap_reach * std::min(p.radius[i], p.radius[j]))) {
                pair(i, j, e, overlap, d / distance);
            }
        }
    }
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const NeighborList::WallEntries& entries = list.walls[w];
        for (std::size_t k = 0; k < entries.particle.size(); ++k) {
            const std::uint32_t i = entries.particle[k];
            const WallContactGeometry g = walls.walls[w].contact(p.position[i], p.radius[i]);
            if (g.overlap > -(gap_reach * p.radius[i])) {
                wall(w, k, i, g);
            }
        }
    }
}

} // namespace

void DemSolver::contacts(PairContacts& pairs, WallContacts& wall_contacts, double gap_reach) const {
    pairs.clear();
    wall_contacts.clear();
    forEachTouching(
        m_particles, m_neighbors, m_walls,
        [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double overlap, const Vec3& n) {
            pairs.push(i, j, overlap, n);
        },
        [&](std::size_t w, std::size_t, std::uint32_t i, const WallContactGeometry& g) {
            wall_contacts.push(i, static_cast<std::uint16_t>(w), g.overlap, g.normal);
        },
        gap_reach);
}

void DemSolver::contactForces(PairContacts& pairs, std::vector<Vec3>& pair_force,
                              WallContacts& wall_contacts, std::vector<Vec3>& wall_force) const {
    contacts(pairs, wall_contacts);
    pair_force.clear();
    wall_force.clear();
    const Particles& p = m_particles;
    const NeighborList& list = m_neighbors;
    // dt = 0: the spring as stored, plus the dashpots at the current velocities.
    const auto force = [](const ContactConstants& c, const ContactKinematics& kin,
                          TangentialHistory history) {
        return hertzMindlin(c, kin, std::sqrt(kin.effective_radius * kin.overlap), 0.0, history)
            .force;
    };
    forEachTouching(
        p, list, m_walls,
        [&](std::uint32_t i, std::uint32_t j, std::uint32_t e, double overlap, const Vec3& n) {
            const double ri = p.radius[i];
            const double rj = p.radius[j];
            const ContactKinematics kin{
                n, overlap,
                contactVelocity(p.velocity[i], p.velocity[j], p.angular_velocity[i],
                                p.angular_velocity[j], ri, rj, n),
                ri * rj / (ri + rj), p.massOf(i) * p.massOf(j) / (p.massOf(i) + p.massOf(j))};
            pair_force.push_back(
                force(m_table.constants(p.material[i], p.material[j]), kin, list.history[e]));
        },
        [&](std::size_t w, std::size_t k, std::uint32_t i, const WallContactGeometry& g) {
            const double ri = p.radius[i];
            const ContactKinematics kin{g.normal, g.overlap,
                                        contactVelocity(p.velocity[i], g.contact_velocity,
                                                        p.angular_velocity[i], Vec3{}, ri, 0.0,
                                                        g.normal),
                                        ri, p.massOf(i)};
            wall_force.push_back(force(m_table.constants(p.material[i], m_walls.walls[w].material),
                                       kin, list.walls[w].history[k]));
        });
}

double DemSolver::elasticEnergy() const {
    const Particles& p = m_particles;
    const NeighborList& list = m_neighbors;
    double energy = 0.0;
    for (std::uint32_t i = 0; i + 1 < list.row_start.size(); ++i) {
        for (std::uint32_t e = list.row_start[i]; e < list.row_start[i + 1]; ++e) {
            const std::uint32_t j = list.neighbor[e];
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
            if (overlap > 0.0) {
                const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
                energy += contactElasticEnergy(m_table(p.material[i], p.material[j]), overlap,
                                               r_eff, list.history[e]);
            }
        }
    }
    for (std::size_t w = 0; w < m_walls.size(); ++w) {
        const NeighborList::WallEntries& entries = list.walls[w];
        for (std::size_t k = 0; k < entries.particle.size(); ++k) {
            const std::uint32_t i = entries.particle[k];
            const WallContactGeometry g = m_walls.walls[w].contact(p.position[i], p.radius[i]);
            if (g.overlap > 0.0) {
                energy += contactElasticEnergy(m_table(p.material[i], m_walls.walls[w].material),
                                               g.overlap, p.radius[i], entries.history[k]);
            }
        }
    }
    return energy;
}

double DemSolver::gravitationalEnergy() const noexcept {
    double energy = 0.0;
    for (std::size_t i = 0; i < m_particles.localCount(); ++i) {
        energy -= m_particles.massOf(i) * dot(m_settings.gravity, m_particles.position[i]);
    }
    return energy;
}

double DemSolver::maxRelativeOverlap() const {
    PairContacts pairs;
    WallContacts walls;
    contacts(pairs, walls);
    double ratio = 0.0;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        const double r = std::min(m_particles.radius[pairs.i[c]], m_particles.radius[pairs.j[c]]);
        ratio = std::max(ratio, pairs.overlap[c] / r);
    }
    for (std::size_t c = 0; c < walls.size(); ++c) {
        ratio = std::max(ratio, walls.overlap[c] / m_particles.radius[walls.particle[c]]);
    }
    return ratio;
}

} // namespace tdem

namespace tdem {

std::size_t DemSolver::memoryBytes() const noexcept {
    const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t identity = bytes(m_entry_conductance) + m_partner_order.memoryBytes() +
                           bytes(m_block_wall_exact_force) + bytes(m_block_wall_exact_heat);
    for (std::size_t c = 0; c < 3; ++c) {
        identity += bytes(m_entry_force[c]) + bytes(m_entry_axis[c]);
    }
    return bytes(m_cross_force) + bytes(m_cross_source) + bytes(m_cross_conductance) +
           bytes(m_block_wall_force) + bytes(m_block_wall_heat) + bytes(m_conductance_sum) +
           m_neighbors.memoryBytes() + identity;
}

} // namespace tdem
