#include "tdem/neighbor/PairBlocks.hpp"

#include <algorithm>

namespace tdem {

std::size_t PairBlocks::blockSize(std::size_t n) noexcept {
    constexpr std::size_t kMaxBlocks = 64;
    constexpr std::size_t kMinSize = 512;
    return std::max(kMinSize, (n + kMaxBlocks - 1) / kMaxBlocks);
}

void PairBlocks::build(std::span<const std::uint32_t> row_start,
                       std::span<const std::uint32_t> neighbor, std::size_t block_size) {
    m_particles = row_start.empty() ? 0 : row_start.size() - 1;
    m_size = block_size > 0 ? block_size : blockSize(m_particles);
    const std::size_t blocks = (m_particles + m_size - 1) / m_size;
    m_cross_start.assign(blocks + 1, 0);
    m_incoming_start.assign(blocks + 1, 0);
    m_reach = 0;
    for (std::uint32_t i = 0; i < m_particles; ++i) {
        for (std::uint32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
            m_reach = std::max(m_reach, neighbor[e] - i);
        }
    }
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t end = endParticle(b);
        std::uint32_t cross = 0;
        for (std::uint32_t e = row_start[firstParticle(b)]; e < row_start[end]; ++e) {
            if (neighbor[e] >= end) {
                ++cross;
                ++m_incoming_start[neighbor[e] / m_size + 1];
            }
        }
        m_cross_start[b + 1] = m_cross_start[b] + cross;
    }
    m_cross_target.resize(m_cross_start[blocks]);
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t end = endParticle(b);
        std::uint32_t s = m_cross_start[b];
        for (std::uint32_t e = row_start[firstParticle(b)]; e < row_start[end]; ++e) {
            if (neighbor[e] >= end) {
                m_cross_target[s++] = neighbor[e];
            }
        }
    }
    for (std::size_t b = 0; b < blocks; ++b) {
        m_incoming_start[b + 1] += m_incoming_start[b];
    }
    // Filling in slot order leaves each block's incoming slots ascending.
    m_incoming_slot.resize(m_incoming_start[blocks]);
    std::vector<std::uint32_t> fill(m_incoming_start.begin(), m_incoming_start.end() - 1);
    for (std::uint32_t s = 0; s < m_cross_target.size(); ++s) {
        m_incoming_slot[fill[m_cross_target[s] / m_size]++] = s;
    }
}

std::size_t PairBlocks::memoryBytes() const noexcept {
    const auto bytes = [](const std::vector<std::uint32_t>& v) {
        return v.capacity() * sizeof(std::uint32_t);
    };
    return bytes(m_cross_start) + bytes(m_cross_target) + bytes(m_incoming_start) +
           bytes(m_incoming_slot);
}

} // namespace tdem
