#include "tdem/parallel/Distribute.hpp"

#include "tdem/parallel/ParticlePacking.hpp"

#include <algorithm>
#include <numeric>

namespace tdem {

namespace {

/// The particles packed in `parts`, all local, in id order.
Particles joinedById(const std::vector<Bytes>& parts) {
    Particles joined;
    for (const Bytes& part : parts) {
        std::size_t at = 0;
        unpackParticles(joined, part, at);
    }
    joined.setLocalCount(joined.size());
    sortById(joined);
    return joined;
}

} // namespace

Particles selectedParticles(const Particles& from, std::span<const std::uint32_t> indices) {
    Bytes bytes;
    packParticles(from, indices, bytes);
    Particles selected;
    std::size_t at = 0;
    unpackParticles(selected, bytes, at);
    selected.setLocalCount(selected.size());
    return selected;
}

Particles ownedParticles(const Particles& whole, const DomainGrid& grid, int rank) {
    std::vector<std::uint32_t> mine;
    for (std::uint32_t k = 0; k < whole.localCount(); ++k) {
        if (grid.ownerOf(whole.position[k]) == rank) {
            mine.push_back(k);
        }
    }
    std::sort(mine.begin(), mine.end(),
              [&](std::uint32_t a, std::uint32_t b) { return whole.id[a] < whole.id[b]; });
    return selectedParticles(whole, mine);
}

Particles sendToOwners(const Particles& share, const DomainGrid& grid, const Communicator& comm) {
    std::vector<std::vector<std::uint32_t>> to(static_cast<std::size_t>(comm.size()));
    for (std::uint32_t k = 0; k < share.localCount(); ++k) {
        to[static_cast<std::size_t>(grid.ownerOf(share.position[k]))].push_back(k);
    }
    std::vector<Bytes> out(to.size());
    for (std::size_t r = 0; r < to.size(); ++r) {
        packParticles(share, to[r], out[r]);
    }
    return joinedById(comm.allToAll(out));
}

Particles gatherById(const Particles& local, const Communicator& comm) {
    std::vector<std::uint32_t> all(local.localCount());
    std::iota(all.begin(), all.end(), 0u);
    Bytes bytes;
    packParticles(local, all, bytes);
    return joinedById(comm.gatherToRoot(bytes));
}

Particles allParticlesById(const Particles& local, const Communicator& comm) {
    std::vector<std::uint32_t> all(local.localCount());
    std::iota(all.begin(), all.end(), 0u);
    Bytes bytes;
    packParticles(local, all, bytes);
    return joinedById(comm.allGatherBytes(bytes));
}

void sortById(Particles& particles) {
    std::vector<std::uint32_t> order(particles.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return particles.id[a] < particles.id[b]; });
    particles.permute(order);
}

void boundingBox(const Particles& particles, Vec3& low, Vec3& high) {
    low = Vec3{};
    high = Vec3{};
    for (std::size_t k = 0; k < particles.size(); ++k) {
        const Vec3& x = particles.position[k];
        low = k == 0 ? x : Vec3{std::min(low.x, x.x), std::min(low.y, x.y), std::min(low.z, x.z)};
        high =
            k == 0 ? x : Vec3{std::max(high.x, x.x), std::max(high.y, x.y), std::max(high.z, x.z)};
    }
}

} // namespace tdem
