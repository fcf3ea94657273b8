#pragma once

#include <atomic>
#include <cstdint>

namespace tdem {

/// One thread's share of the contact pass's blocks, [front, back): its owner takes blocks from
/// the front, a thread that has run out of its own takes the last ones from the back. Both ends
/// live in one atomic word, so every block is taken exactly once, however the takes interleave.
/// Only the owners of blocks change: what a block's work writes is published by the barrier that
/// follows the phase, so the takes need no ordering of their own (relaxed).
class BlockRange {
public:
    void reset(std::uint32_t front, std::uint32_t back) noexcept {
        m_ends.store(pack(front, back), std::memory_order_relaxed);
    }
    /// The front block into `block`, or false when none is left.
    bool takeFront(std::uint32_t& block) noexcept {
        std::uint64_t ends = m_ends.load(std::memory_order_relaxed);
        while (front(ends) < back(ends)) {
            if (m_ends.compare_exchange_weak(ends, pack(front(ends) + 1, back(ends)),
                                             std::memory_order_relaxed)) {
                block = front(ends);
                return true;
            }
        }
        return false;
    }
    /// The back block into `block`, or false when none is left.
    bool takeBack(std::uint32_t& block) noexcept {
        std::uint64_t ends = m_ends.load(std::memory_order_relaxed);
        while (front(ends) < back(ends)) {
            if (m_ends.compare_exchange_weak(ends, pack(front(ends), back(ends) - 1),
                                             std::memory_order_relaxed)) {
                block = back(ends) - 1;
                return true;
            }
        }
        return false;
    }
    /// Blocks not yet taken (a snapshot).
    std::uint32_t left() const noexcept {
        const std::uint64_t ends = m_ends.load(std::memory_order_relaxed);
        return front(ends) < back(ends) ? back(ends) - front(ends) : 0;
    }

private:
    static std::uint64_t pack(std::uint32_t f, std::uint32_t b) noexcept {
        return std::uint64_t{f} << 32 | b;
    }
    static std::uint32_t front(std::uint64_t ends) noexcept {
        return static_cast<std::uint32_t>(ends >> 32);
    }
    static std::uint32_t back(std::uint64_t ends) noexcept {
        return static_cast<std::uint32_t>(ends);
    }

    // A line of its own: the owner takes from it at every block, the other threads read it.
    alignas(64) std::atomic<std::uint64_t> m_ends{0};
};

} // namespace tdem
