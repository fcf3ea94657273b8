#include "tdem/parallel/DistributedDem.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/parallel/Distribute.hpp"
#include "tdem/parallel/HistoryTable.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

namespace tdem {

DomainGrid decompositionFor(const Particles& whole, int ranks, std::optional<GridShape> forced,
                            double min_width) {
    Vec3 low;
    Vec3 high;
    boundingBox(whole, low, high);
    return decompositionFor(low, high, ranks, forced, min_width);
}

DomainGrid decompositionFor(const Vec3& low, const Vec3& high, int ranks,
                            std::optional<GridShape> forced, double min_width) {
    if (forced && forced->count() != ranks) {
        throw Error(fmt::format("--grid {}: {} sub-domains for {} ranks; give a grid whose "
                                "product is the rank count",
                                forced->text(), forced->count(), ranks));
    }
    const GridShape shape = forced ? *forced : chooseGridShape(high - low, ranks, min_width);
    return {shape, low, high};
}

DistributedDem::DistributedDem(const Particles& whole, Walls walls, std::vector<Material> materials,
                               DemSettings settings, std::optional<DomainGrid> grid,
                               DecompositionSettings decomposition)
    : m_walls(std::move(walls)) {
    double smallest = std::numeric_limits<double>::infinity();
    double largest = 0.0;
    for (const double r : whole.radius) {
        smallest = std::min(smallest, r);
        largest = std::max(largest, r);
    }
    resolveSkins(settings, whole.empty() ? 0.02 : smallest);
    decomposition.max_skin = settings.max_skin;
    const Communicator comm;
    const double min_width = 2.0 * largest + settings.max_skin + decomposition.list_reach;
    DomainGrid chosen =
        grid ? std::move(*grid) : decompositionFor(whole, comm.size(), std::nullopt, min_width);
    m_particles = ownedParticles(whole, chosen, comm.rank());
    m_exchange = std::make_unique<DomainExchange>(comm, std::move(chosen), largest, decomposition);
    m_solver = std::make_unique<DemSolver>(m_particles, m_walls, std::move(materials), settings);
    m_solver->attachExchange(m_exchange.get());
}

void DistributedDem::adopt(const DemSolver& whole) {
    const Particles& from = whole.particles();
    // (id, index) sorted by id: a bed's ids need not be 0 .. N-1 (a LAMMPS data file's start at 1).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> index_of(from.localCount());
    for (std::uint32_t k = 0; k < from.localCount(); ++k) {
        index_of[k] = {from.id[k], k};
    }
    std::sort(index_of.begin(), index_of.end());
    for (std::size_t i = 0; i < m_particles.localCount(); ++i) {
        const auto found =
            std::lower_bound(index_of.begin(), index_of.end(),
                             std::pair<std::uint32_t, std::uint32_t>{m_particles.id[i], 0});
        if (found == index_of.end() || found->first != m_particles.id[i]) {
            throw Error(fmt::format("resume under MPI: particle {} is not in the checkpoint's bed",
                                    m_particles.id[i]));
        }
        const std::uint32_t k = found->second;
        m_particles.force[i] = from.force[k];
        m_particles.torque[i] = from.torque[k];
    }
    m_walls = whole.walls();
    HistoryTable histories;
    histories.collect(from, whole.neighbors());
    histories.seal();
    NeighborList list = m_solver->neighbors();
    histories.restore(m_particles, list);
    m_solver->restoreState(whole.time(), whole.stepCount(), std::move(list));
}

} // namespace tdem
