#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

/// A byte buffer for messages between ranks.
using Bytes = std::vector<std::byte>;

/// `text`'s characters as a message's bytes, and a message's bytes as text (error messages, a
/// .pvd's text).
Bytes bytesOf(std::string_view text);
std::string textOf(std::span<const std::byte> bytes);

/// What this process has sent so far, by every Communicator of it together: the point-to-point
/// messages to another rank and their bytes, and the collective calls with the bytes this rank
/// put into them (what `tdem bench` reports per step under MPI: the decomposition's traffic).
struct CommTraffic {
    std::uint64_t messages = 0;
    std::uint64_t message_bytes = 0;
    std::uint64_t collectives = 0;
    std::uint64_t collective_bytes = 0;

    /// The traffic since `before`, a reading of this process taken earlier.
    CommTraffic since(const CommTraffic& before) const noexcept {
        return {messages - before.messages, message_bytes - before.message_bytes,
                collectives - before.collectives, collective_bytes - before.collective_bytes};
    }
};

/// The ranks of a run and the few collective operations the decomposition needs: a thin wrapper
/// of MPI_COMM_WORLD in an MPI build (TDEM_MPI), one rank otherwise, so that the same code runs
/// in both. Every call is collective (all ranks call it, in the same order) unless it says
/// otherwise. Reductions that round (sums of doubles) are not offered: a caller gathers the
/// parts and adds them in an order of its choosing, so the result does not depend on MPI's.
class Communicator {
public:
    /// The world: every rank mpirun started (MPI must be initialised, see MpiSession), or the one
    /// rank of a serial build or a run without mpirun.
    Communicator();

    int rank() const noexcept { return m_rank; }
    int size() const noexcept { return m_size; }
    /// True in an MPI build with MPI initialised (even on one rank).
    static bool usesMpi() noexcept;
    /// This process's traffic since it started (zero in a serial build or on one rank).
    static CommTraffic traffic() noexcept;

    /// The largest of every rank's `value`.
    double maxOf(double value) const;
    /// Element-wise sums of every rank's `values` (the same length on each): integers, exact.
    std::vector<std::uint64_t> sumOf(std::span<const std::uint64_t> values) const;
    /// Every rank's `values` (the same length on each), rank after rank.
    std::vector<double> allGather(std::span<const double> values) const;
    /// Sends `out[r]` to rank r (out has size() buffers); returns what each rank sent here, by
    /// rank.
    std::vector<Bytes> allToAll(const std::vector<Bytes>& out) const;
    /// Sends `out` to rank `to` and receives from rank `from` at once (either -1: none; then an
    /// empty buffer comes back). Collective between the pairs involved only.
    Bytes sendReceive(std::span<const std::byte> out, int to, int from) const;
    /// sendReceive() when both sides know the size: `in_size` bytes come from `from` (one
    /// message each way instead of two; the ghost updates of every step).
    Bytes sendReceive(std::span<const std::byte> out, int to, int from, std::size_t in_size) const;
    /// Rank 0 gets every rank's `mine`, by rank; the others get an empty list.
    std::vector<Bytes> gatherToRoot(std::span<const std::byte> mine) const;
    /// Rank 0's `data` on every rank.
    Bytes broadcast(Bytes data) const;
    /// Every rank's `mine`, by rank, on every rank (a gather to rank 0, then a broadcast).
    std::vector<Bytes> allGatherBytes(std::span<const std::byte> mine) const;
    /// Whether any rank passed true (an exact reduction: every rank gets the same answer).
    bool anyOf(bool mine) const;

private:
    int m_rank = 0;
    int m_size = 1;
};

} // namespace tdem
