#include "tdem/parallel/Distribute.hpp"

#include "tdem/parallel/ParticlePacking.hpp"

#include <algorithm>
#include <numeric>

namespace tdem {

Particles ownedParticles(const Particles& whole, const DomainGrid& grid, int rank) {
    std::vector<std::uint32_t> mine;
    for (std::uint32_t k = 0; k < whole.localCount(); ++k) {
        if (grid.ownerOf(whole.position[k]) == rank) {
            mine.push_back(k);
        }
    }
    std::sort(mine.begin(), mine.end(),
              [&](std::uint32_t a, std::uint32_t b) { return whole.id[a] < whole.id[b]; });
    Bytes bytes;
    packParticles(whole, mine, bytes);
    Particles owned;
    std::size_t at = 0;
    unpackParticles(owned, bytes, at);
    owned.setLocalCount(owned.size());
    return owned;
}

Particles gatherById(const Particles& local, const Communicator& comm) {
    std::vector<std::uint32_t> all(local.localCount());
    std::iota(all.begin(), all.end(), 0u);
    Bytes bytes;
    packParticles(local, all, bytes);
    const std::vector<Bytes> parts = comm.gatherToRoot(bytes);
    Particles gathered;
    for (const Bytes& part : parts) {
        std::size_t at = 0;
        unpackParticles(gathered, part, at);
    }
    gathered.setLocalCount(gathered.size());
    sortById(gathered);
    return gathered;
}

Particles allParticlesById(const Particles& local, const Communicator& comm) {
    std::vector<std::uint32_t> all(local.localCount());
    std::iota(all.begin(), all.end(), 0u);
    Bytes bytes;
    packParticles(local, all, bytes);
    Particles gathered;
    for (const Bytes& part : comm.allGatherBytes(bytes)) {
        std::size_t at = 0;
        unpackParticles(gathered, part, at);
    }
    gathered.setLocalCount(gathered.size());
    sortById(gathered);
    return gathered;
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
