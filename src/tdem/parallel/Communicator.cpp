#include "tdem/parallel/Communicator.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>
#include <string>

#ifdef TDEM_MPI
#include <mpi.h>
#endif

namespace tdem {

namespace {

/// The process's traffic (Communicator::traffic): atomic, as a call may come from any thread.
struct TrafficCounters {
    std::atomic<std::uint64_t> messages{0};
    std::atomic<std::uint64_t> message_bytes{0};
    std::atomic<std::uint64_t> collectives{0};
    std::atomic<std::uint64_t> collective_bytes{0};
};

TrafficCounters& counters() noexcept {
    static TrafficCounters the_counters;
    return the_counters;
}

} // namespace

CommTraffic Communicator::traffic() noexcept {
    const TrafficCounters& c = counters();
    return {c.messages.load(std::memory_order_relaxed),
            c.message_bytes.load(std::memory_order_relaxed),
            c.collectives.load(std::memory_order_relaxed),
            c.collective_bytes.load(std::memory_order_relaxed)};
}

#ifdef TDEM_MPI
namespace {

/// Books `calls` collective calls into which this rank put `bytes`.
void countCollective(std::uint64_t calls, std::uint64_t bytes) noexcept {
    counters().collectives.fetch_add(calls, std::memory_order_relaxed);
    counters().collective_bytes.fetch_add(bytes, std::memory_order_relaxed);
}

/// Books one message of `bytes` to rank `to` (none when `to` < 0: MPI_PROC_NULL).
void countMessage(int to, std::uint64_t bytes) noexcept {
    if (to >= 0) {
        counters().messages.fetch_add(1, std::memory_order_relaxed);
        counters().message_bytes.fetch_add(bytes, std::memory_order_relaxed);
    }
}

bool mpiInitialised() noexcept {
    int initialised = 0;
    int finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised != 0 && finalised == 0;
}

int checkedCount(std::size_t bytes) {
    if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw Error("MPI: a message of " + std::to_string(bytes) +
                    " bytes exceeds MPI's int count; use more ranks");
    }
    return static_cast<int>(bytes);
}

/// Exclusive prefix sums of `counts` (MPI's displacements) and their total.
std::vector<int> displacements(const std::vector<int>& counts, std::size_t& total) {
    std::vector<int> displacement(counts.size(), 0);
    total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
        displacement[r] = checkedCount(total);
        total += static_cast<std::size_t>(counts[r]);
    }
    checkedCount(total);
    return displacement;
}

} // namespace

bool Communicator::usesMpi() noexcept {
    return mpiInitialised();
}

Communicator::Communicator() {
    if (mpiInitialised()) {
        MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
        MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    }
}

double Communicator::maxOf(double value) const {
    if (m_size == 1) {
        return value;
    }
    double result = value;
    countCollective(1, sizeof(value));
    MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return result;
}

std::vector<std::uint64_t> Communicator::sumOf(std::span<const std::uint64_t> values) const {
    std::vector<std::uint64_t> result(values.begin(), values.end());
    if (m_size > 1 && !values.empty()) {
        countCollective(1, values.size_bytes());
        MPI_Allreduce(values.data(), result.data(), checkedCount(values.size()), MPI_UINT64_T,
                      MPI_SUM, MPI_COMM_WORLD);
    }
    return result;
}

std::vector<double> Communicator::allGather(std::span<const double> values) const {
    std::vector<double> result(values.size() * static_cast<std::size_t>(m_size));
    if (m_size == 1) {
        std::copy(values.begin(), values.end(), result.begin());
    } else if (!values.empty()) {
        countCollective(1, values.size_bytes());
        MPI_Allgather(values.data(), checkedCount(values.size()), MPI_DOUBLE, result.data(),
                      checkedCount(values.size()), MPI_DOUBLE, MPI_COMM_WORLD);
    }
    return result;
}

std::vector<Bytes> Communicator::allToAll(const std::vector<Bytes>& out) const {
    if (m_size == 1) {
        return out;
    }
    std::vector<int> send_counts(out.size());
    Bytes send;
    for (std::size_t r = 0; r < out.size(); ++r) {
        send_counts[r] = checkedCount(out[r].size());
        send.insert(send.end(), out[r].begin(), out[r].end());
    }
    std::vector<int> receive_counts(out.size());
    // What leaves this rank: its counts and every part but its own.
    countCollective(2, send_counts.size() * sizeof(int) + send.size() -
                           out[static_cast<std::size_t>(m_rank)].size());
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::size_t send_total = 0;
    std::size_t receive_total = 0;
    const std::vector<int> send_at = displacements(send_counts, send_total);
    const std::vector<int> receive_at = displacements(receive_counts, receive_total);
    Bytes receive(receive_total);
    MPI_Alltoallv(send.data(), send_counts.data(), send_at.data(), MPI_BYTE, receive.data(),
                  receive_counts.data(), receive_at.data(), MPI_BYTE, MPI_COMM_WORLD);
    std::vector<Bytes> in(out.size());
    for (std::size_t r = 0; r < out.size(); ++r) {
        const auto begin = receive.begin() + receive_at[r];
        in[r].assign(begin, begin + receive_counts[r]);
    }
    return in;
}

Bytes Communicator::sendReceive(std::span<const std::byte> out, int to, int from) const {
    // The size first, then the bytes: a rank learns how much its neighbour sends.
    constexpr int kSizeTag = 1;
    constexpr int kDataTag = 2;
    const std::uint64_t out_size = out.size();
    std::uint64_t in_size = 0;
    const int dest = to < 0 ? MPI_PROC_NULL : to;
    const int source = from < 0 ? MPI_PROC_NULL : from;
    countMessage(to, sizeof(out_size));
    countMessage(to, out.size());
    MPI_Sendrecv(&out_size, 1, MPI_UINT64_T, dest, kSizeTag, &in_size, 1, MPI_UINT64_T, source,
                 kSizeTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Bytes in(source == MPI_PROC_NULL ? 0 : in_size);
    MPI_Sendrecv(out.data(), checkedCount(out.size()), MPI_BYTE, dest, kDataTag, in.data(),
                 checkedCount(in.size()), MPI_BYTE, source, kDataTag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
    return in;
}

Bytes Communicator::sendReceive(std::span<const std::byte> out, int to, int from,
                                std::size_t in_size) const {
    constexpr int kKnownTag = 3;
    const int source = from < 0 ? MPI_PROC_NULL : from;
    Bytes in(source == MPI_PROC_NULL ? 0 : in_size);
    countMessage(to, out.size());
    MPI_Sendrecv(out.data(), checkedCount(out.size()), MPI_BYTE, to < 0 ? MPI_PROC_NULL : to,
                 kKnownTag, in.data(), checkedCount(in.size()), MPI_BYTE, source, kKnownTag,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return in;
}

std::vector<Bytes> Communicator::gatherToRoot(std::span<const std::byte> mine) const {
    if (m_size == 1) {
        return {Bytes(mine.begin(), mine.end())};
    }
    const int count = checkedCount(mine.size());
    std::vector<int> counts(m_rank == 0 ? static_cast<std::size_t>(m_size) : 0);
    countCollective(2, m_rank == 0 ? 0 : sizeof(count) + mine.size()); // rank 0 keeps its own
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::size_t total = 0;
    const std::vector<int> at = displacements(counts, total);
    Bytes all(total);
    MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE, 0,
                MPI_COMM_WORLD);
    std::vector<Bytes> parts(counts.size());
    for (std::size_t r = 0; r < counts.size(); ++r) {
        parts[r].assign(all.begin() + at[r], all.begin() + at[r] + counts[r]);
    }
    return parts;
}

Bytes Communicator::broadcast(Bytes data) const {
    if (m_size == 1) {
        return data;
    }
    std::uint64_t size = data.size();
    countCollective(2, m_rank == 0 ? sizeof(size) + size : 0); // only the root sends
    MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    data.resize(size);
    MPI_Bcast(data.data(), checkedCount(data.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
    return data;
}

#else

// The serial build: one rank, whose collectives return its own data.
bool Communicator::usesMpi() noexcept {
    return false;
}
Communicator::Communicator() = default;
double Communicator::maxOf(double value) const {
    return value;
}
std::vector<std::uint64_t> Communicator::sumOf(std::span<const std::uint64_t> values) const {
    return {values.begin(), values.end()};
}
std::vector<double> Communicator::allGather(std::span<const double> values) const {
    return {values.begin(), values.end()};
}
std::vector<Bytes> Communicator::allToAll(const std::vector<Bytes>& out) const {
    return out;
}
Bytes Communicator::sendReceive(std::span<const std::byte>, int, int) const {
    return {};
}
Bytes Communicator::sendReceive(std::span<const std::byte>, int, int, std::size_t) const {
    return {};
}
std::vector<Bytes> Communicator::gatherToRoot(std::span<const std::byte> mine) const {
    return {Bytes(mine.begin(), mine.end())};
}
Bytes Communicator::broadcast(Bytes data) const {
    return data;
}

#endif

Bytes bytesOf(std::string_view text) {
    Bytes bytes(text.size());
    if (!text.empty()) { // (memcpy takes no null pointer, which an empty vector's data() may be)
        std::memcpy(bytes.data(), text.data(), text.size());
    }
    return bytes;
}

std::string textOf(std::span<const std::byte> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::vector<Bytes> Communicator::allGatherBytes(std::span<const std::byte> mine) const {
    if (m_size == 1) {
        return {Bytes(mine.begin(), mine.end())};
    }
    // Rank 0 joins the parts behind their sizes, so one broadcast carries them all.
    Bytes joined;
    for (const Bytes& part : gatherToRoot(mine)) {
        const std::uint64_t size = part.size();
        const auto* size_bytes = reinterpret_cast<const std::byte*>(&size);
        joined.insert(joined.end(), size_bytes, size_bytes + sizeof(size));
        joined.insert(joined.end(), part.begin(), part.end());
    }
    joined = broadcast(std::move(joined));
    std::vector<Bytes> parts;
    for (std::size_t at = 0; at + sizeof(std::uint64_t) <= joined.size();) {
        std::uint64_t size = 0;
        std::memcpy(&size, joined.data() + at, sizeof(size));
        at += sizeof(size);
        parts.emplace_back(joined.begin() + static_cast<std::ptrdiff_t>(at),
                           joined.begin() + static_cast<std::ptrdiff_t>(at + size));
        at += size;
    }
    return parts;
}

bool Communicator::anyOf(bool mine) const {
    const std::uint64_t value = mine ? 1 : 0;
    return sumOf(std::span<const std::uint64_t>(&value, 1))[0] > 0;
}

} // namespace tdem
