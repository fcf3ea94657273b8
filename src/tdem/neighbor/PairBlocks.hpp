#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace tdem {

/// The particles cut into consecutive blocks, so that the contact pass can add each pair's force
/// straight into the particles and still sum every particle's forces in one fixed order, whatever
/// the thread count.
///
/// Block b holds particles [b size, (b + 1) size) and the list rows of those particles. A row's
/// neighbours j > i lie in the same block or a later one (the particles are sorted along a
/// space-filling curve, so mostly the same). One thread walks a block's entries in order and adds
/// each force to both particles when both are in the block; an entry whose j is in a later block
/// is a *cross* entry: its force goes to a slot (numbered in entry order, block by block), and
/// after all blocks are done each block adds the slots aimed at its particles, in slot order.
/// Every particle thus receives its block's entries in entry order, then its cross slots in slot
/// order: an order fixed by the list alone. The block size depends on the particle count only.
///
/// Only cross entries need a stored force (a quarter of the entries at 100 000 spheres) instead
/// of every entry.
class PairBlocks {
public:
    /// Particles per block for a bed of n: at most 64 blocks, at least 512 particles each, so a
    /// block's rows are long enough to keep cross entries few and there are still blocks enough
    /// to share between threads.
    static std::size_t blockSize(std::size_t n) noexcept;

    /// Indexes the rows (CSR: row_start, n + 1 offsets, and neighbor, see NeighborList) in blocks
    /// of `block_size` particles; 0: blockSize(n).
    void build(std::span<const std::uint32_t> row_start, std::span<const std::uint32_t> neighbor,
               std::size_t block_size);

    std::size_t count() const noexcept {
        return m_cross_start.empty() ? 0 : m_cross_start.size() - 1;
    }
    std::size_t size() const noexcept { return m_size; }
    /// The first particle of block b; for b = count(), the particle count.
    std::size_t firstParticle(std::size_t b) const noexcept {
        return std::min(b * m_size, m_particles);
    }
    std::size_t endParticle(std::size_t b) const noexcept {
        return std::min((b + 1) * m_size, m_particles);
    }
    /// Slots in all: one per cross entry.
    std::size_t slots() const noexcept { return m_cross_target.size(); }
    /// Block b's first cross slot (its cross entries take the next ones, in entry order).
    std::uint32_t firstSlot(std::size_t b) const noexcept { return m_cross_start[b]; }
    /// The slots aimed at block b's particles, ascending: incomingSlots()[incomingBegin(b) ..
    /// incomingBegin(b + 1)).
    std::uint32_t incomingBegin(std::size_t b) const noexcept { return m_incoming_start[b]; }
    const std::vector<std::uint32_t>& incomingSlots() const noexcept { return m_incoming_slot; }
    /// The particle j of each slot's entry.
    const std::vector<std::uint32_t>& slotTarget() const noexcept { return m_cross_target; }

    /// The largest j - i of any entry: how far past its rows the contact pass reads particles
    /// (~2500 on the paper's cylinder sorted along the Morton curve, whatever the bed's height).
    std::uint32_t reach() const noexcept { return m_reach; }

    std::size_t memoryBytes() const noexcept;

private:
    std::size_t m_size = 1;
    std::size_t m_particles = 0;
    std::uint32_t m_reach = 0;
    std::vector<std::uint32_t> m_cross_start;
    std::vector<std::uint32_t> m_cross_target;
    std::vector<std::uint32_t> m_incoming_start;
    std::vector<std::uint32_t> m_incoming_slot;
};

} // namespace tdem
