#pragma once

#include "tdem/parallel/Communicator.hpp"
#include "tdem/parallel/Distribute.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/parallel/HistoryTable.hpp"
#include "tdem/parallel/ParticlePacking.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <vector>

namespace tdem::test {

/// Every rank's local particles, in id order, on every rank (gathered on rank 0, broadcast).
inline Particles everyParticle(const Particles& local, const Communicator& comm) {
    const Particles root = gatherById(local, comm);
    Bytes bytes;
    if (comm.rank() == 0) {
        std::vector<std::uint32_t> all(root.size());
        for (std::uint32_t k = 0; k < all.size(); ++k) {
            all[k] = k;
        }
        packParticles(root, all, bytes);
    }
    bytes = comm.broadcast(std::move(bytes));
    Particles whole;
    std::size_t at = 0;
    unpackParticles(whole, bytes, at);
    whole.setLocalCount(whole.size());
    return whole;
}

/// The particles k of `whole` with k % size == rank, every field kept: this rank's share of a
/// bed split with no regard to where its particles lie, as a file's rows are (readBedShare).
inline Particles roundRobinShare(const Particles& whole, const Communicator& comm) {
    std::vector<std::uint32_t> mine;
    for (auto k = static_cast<std::uint32_t>(comm.rank()); k < whole.localCount();
         k += static_cast<std::uint32_t>(comm.size())) {
        mine.push_back(k);
    }
    return selectedParticles(whole, mine);
}

/// Gravity, dt = 0.2 t_R of spheres of `radius` (Material{}), a skin of 20 um growing to 100 um
/// while spheres move fast: the settings of the suite's sub-millimetre beds.
inline DemSettings smallBedSettings(double radius) {
    DemSettings s{{0, 0, -9.81}, 0.2 * rayleighTime(Material{}, radius)};
    s.skin = 2e-5;
    s.max_skin = 1e-4;
    return s;
}

/// The plane z = 0, normal up, called "bottom".
inline Walls floorAtZero() {
    Walls walls;
    walls.walls.push_back({"bottom", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    return walls;
}

/// The sum over ranks of an integer (every rank gets it).
inline std::uint64_t totalOver(const Communicator& comm, std::uint64_t value) {
    return comm.sumOf(std::span<const std::uint64_t>(&value, 1))[0];
}

/// A shape for `ranks` ranks by index (cycling through those listed per rank count): the tests
/// run the same checks on several grids, corners included.
inline std::vector<GridShape> shapesFor(int ranks) {
    switch (ranks) {
    case 1:
        return {GridShape{{1, 1, 1}}};
    case 2:
        return {GridShape{{2, 1, 1}}, GridShape{{1, 1, 2}}};
    case 3:
        return {GridShape{{3, 1, 1}}, GridShape{{1, 3, 1}}};
    case 4:
        return {GridShape{{2, 2, 1}}, GridShape{{2, 1, 2}}, GridShape{{1, 2, 2}}};
    default:
        return {GridShape{{ranks, 1, 1}}};
    }
}

/// A pair of a particle and a ghost is computed on both ranks: the two copies of its history
/// must be equal bit for bit (on rank 0; returns how many pairs had two copies).
inline std::size_t expectBothCopiesAgree(const DistributedDem& run) {
    HistoryTable table;
    table.collect(run.particles(), run.solver().neighbors());
    Bytes mine;
    for (const HistoryTable::PairRecord& r : table.pairs()) {
        appendBytes(mine, r);
    }
    std::vector<HistoryTable::PairRecord> all;
    for (const Bytes& part : run.communicator().gatherToRoot(mine)) {
        for (std::size_t at = 0; at + sizeof(HistoryTable::PairRecord) <= part.size();
             at += sizeof(HistoryTable::PairRecord)) {
            HistoryTable::PairRecord r{};
            std::memcpy(&r, part.data() + at, sizeof(r));
            all.push_back(r);
        }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const auto& l, const auto& r) { return l.key() < r.key(); });
    std::size_t twice = 0;
    for (std::size_t k = 0; k + 1 < all.size(); ++k) {
        if (all[k].key() == all[k + 1].key()) {
            ++twice;
            EXPECT_EQ(all[k].history.spring_force, all[k + 1].history.spring_force)
                << "pair " << all[k].a << "-" << all[k].b;
            EXPECT_EQ(all[k].history.overlap, all[k + 1].history.overlap);
        }
    }
    return twice;
}

} // namespace tdem::test
