// The traffic a rank reports (Communicator::traffic, printed by `tdem bench` under MPI): each
// message to another rank and its bytes, none to MPI_PROC_NULL, the collectives with the bytes a
// rank puts in; and on a bed stepping between list builds exactly one motion record per ghost
// per step, the figure the scaling model in docs/performance.md starts from.

#include "mpi/Distributed.hpp"

#include <gtest/gtest.h>

namespace tdem {
namespace {

/// The ranks in a line: the next rank (-1 after the last) and the previous one (-1 before the
/// first).
int nextRank(const Communicator& comm) {
    return comm.rank() + 1 < comm.size() ? comm.rank() + 1 : -1;
}
int previousRank(const Communicator& comm) {
    return comm.rank() > 0 ? comm.rank() - 1 : -1;
}

TEST(MpiTraffic, EachMessageToAnotherRankCountsWithItsBytesAndNoneToTheNullRank) {
    const Communicator comm;
    const int to = nextRank(comm);
    const int from = previousRank(comm);
    const std::uint64_t sends = to >= 0 ? 1 : 0;

    const Bytes hundred(100, std::byte{7});
    CommTraffic before = Communicator::traffic();
    const Bytes known = comm.sendReceive(hundred, to, from, from >= 0 ? 100 : 0);
    CommTraffic sent = Communicator::traffic().since(before);
    EXPECT_EQ(sent.messages, sends);
    EXPECT_EQ(sent.message_bytes, 100 * sends);
    EXPECT_EQ(sent.collectives, 0U);
    EXPECT_EQ(known.size(), from >= 0 ? 100U : 0U);

    // A size the receiver does not know: its 8-byte length goes first, as a message of its own.
    const Bytes odd(37, std::byte{1});
    before = Communicator::traffic();
    const Bytes unknown = comm.sendReceive(odd, to, from);
    sent = Communicator::traffic().since(before);
    EXPECT_EQ(sent.messages, 2 * sends);
    EXPECT_EQ(sent.message_bytes, (sizeof(std::uint64_t) + 37) * sends);
    EXPECT_EQ(unknown.size(), from >= 0 ? 37U : 0U);
}

TEST(MpiTraffic, CollectivesCountWithTheBytesEachRankPutsIn) {
    const Communicator comm;
    const bool several = comm.size() > 1; // one rank talks to nobody
    CommTraffic before = Communicator::traffic();
    EXPECT_EQ(comm.maxOf(static_cast<double>(comm.rank())), static_cast<double>(comm.size() - 1));
    CommTraffic sent = Communicator::traffic().since(before);
    EXPECT_EQ(sent.collectives, several ? 1U : 0U);
    EXPECT_EQ(sent.collective_bytes, several ? sizeof(double) : 0U);
    EXPECT_EQ(sent.messages, 0U);

    // A broadcast is its size, then its bytes; only the root sends.
    before = Communicator::traffic();
    const Bytes fifty = comm.broadcast(Bytes(comm.rank() == 0 ? 50 : 0, std::byte{3}));
    sent = Communicator::traffic().since(before);
    EXPECT_EQ(fifty.size(), 50U);
    EXPECT_EQ(sent.collectives, several ? 2U : 0U);
    EXPECT_EQ(sent.collective_bytes, several && comm.rank() == 0 ? sizeof(std::uint64_t) + 50 : 0U);
}

constexpr double kTrafficRadius = 0.0004;

/// 8 x 8 x 8 spheres 1 mm apart (none touching), at rest with no gravity: the lists stay.
Particles restingLattice() {
    Particles p;
    for (int k = 0; k < 8; ++k) {
        for (int j = 0; j < 8; ++j) {
            for (int i = 0; i < 8; ++i) {
                p.add(Vec3{i + 0.5, j + 0.5, k + 0.5} * 0.001, kTrafficRadius);
            }
        }
    }
    return p;
}

// Between list builds a step sends each ghost's motion once, wherever it comes from (a ghost
// across a corner is forwarded, but each ghost slot is filled by one record): over the ranks,
// bytes sent = steps x ghosts x kMotionBytes, on every grid shape.
TEST(MpiTraffic, BetweenListBuildsAStepSendsOneMotionRecordPerGhost) {
    const Communicator comm;
    const Particles bed = restingLattice();
    DemSettings settings = test::smallBedSettings(kTrafficRadius);
    settings.gravity = Vec3{};
    for (const GridShape& shape : test::shapesFor(comm.size())) {
        SCOPED_TRACE(shape.text());
        DistributedDem run(bed, test::floorAtZero(), {Material{}}, settings,
                           decompositionFor(bed, comm.size(), shape, 0.0));
        const Particles& p = run.particles();
        const std::size_t builds = run.solver().neighbors().builds();
        constexpr std::uint64_t kSteps = 7;
        const CommTraffic before = Communicator::traffic();
        run.solver().run(kSteps);
        const CommTraffic sent = Communicator::traffic().since(before);
        ASSERT_EQ(run.solver().neighbors().builds(), builds) << "a list build inside the steps";
        const std::uint64_t ghosts = test::totalOver(comm, p.size() - p.localCount());
        EXPECT_EQ(test::totalOver(comm, sent.message_bytes), kSteps * ghosts * kMotionBytes);
        if (comm.size() > 1) {
            EXPECT_GT(ghosts, 0U);
        }
    }
}

} // namespace
} // namespace tdem
