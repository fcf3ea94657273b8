// The beds the static heat stage goes on from under MPI arrive in shares (docs/reliability.md,
// "Heat under MPI"): a compressed bed is each rank's own particles (BedView::heatShare), a bed
// read back on a resume each rank's rows of its file (readBedShare); no rank holds the whole bed,
// and together the shares are the bed, bit for bit.

#include "tdem/workflow/BedShare.hpp"

#include "mpi/Distributed.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/workflow/BedView.hpp"
#include "unit/io/TestFiles.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace tdem {
namespace {

namespace fs = std::filesystem;

constexpr double kShareRadius = 0.0005;

/// 10 x 10 x 4 spheres on a 1 mm lattice, every field but the derived ones set apart.
Particles shareBed() {
    Particles p;
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 10; ++j) {
            for (int i = 0; i < 10; ++i) {
                const std::size_t n = p.add(Vec3{i + 0.5, j + 0.5, k + 0.5} * 0.001,
                                            kShareRadius * (1.0 + 1e-3 * ((i + j + k) % 7)), 0,
                                            300.0 + 0.37 * static_cast<double>(i + 10 * j));
                p.velocity[n] = Vec3{1e-3 * i, -1e-3 * j, 1e-4 * k};
                p.angular_velocity[n] = Vec3{0.1 * k, 0.0, -0.2 * i};
            }
        }
    }
    return p;
}

/// A folder every rank sees (rank 0 makes it empty first).
fs::path sharedFolder(const Communicator& comm, const std::string& name) {
    const fs::path dir =
        fs::path(::testing::TempDir()) / ("tdem-" + name + "-" + std::to_string(comm.size()));
    if (comm.rank() == 0) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    comm.maxOf(0.0); // every rank past the removal
    return dir;
}

void expectSameParticles(const Particles& a, const Particles& b) {
    ASSERT_EQ(a.localCount(), b.localCount());
    for (std::size_t k = 0; k < a.localCount(); ++k) {
        EXPECT_EQ(a.id[k], b.id[k]);
        EXPECT_EQ(a.position[k], b.position[k]) << k;
        EXPECT_EQ(a.radius[k], b.radius[k]) << k;
        EXPECT_EQ(a.velocity[k], b.velocity[k]) << k;
        EXPECT_EQ(a.angular_velocity[k], b.angular_velocity[k]) << k;
        EXPECT_EQ(a.temperature[k], b.temperature[k]) << k;
        EXPECT_EQ(a.material[k], b.material[k]) << k;
    }
}

TEST(MpiBedShare, EachRankReadsItsRowsOfTheFileAndTogetherTheyAreTheBed) {
    const Communicator comm;
    const fs::path dir = sharedFolder(comm, "bed-share");
    const Particles bed = shareBed();
    if (comm.rank() == 0) {
        writeParticlesCsv(dir / "state.csv", bed);
    }
    comm.maxOf(0.0); // the file is whole
    const Particles share = readBedShare(dir / "state.csv", comm);
    const std::size_t n = bed.size();
    const auto ranks = static_cast<std::size_t>(comm.size());
    // Rows r, r + P, ...: N / P of them, rounded up on the first N % P ranks.
    const std::size_t expected = n / ranks + (static_cast<std::size_t>(comm.rank()) < n % ranks);
    EXPECT_EQ(share.localCount(), expected);
    EXPECT_EQ(test::totalOver(comm, share.localCount()), n);
    expectSameParticles(test::everyParticle(share, comm),
                        readParticleFile(dir / "state.csv").particles);
}

TEST(MpiBedShare, ABadRowOnOneRanksShareIsEveryRanksError) {
    const Communicator comm;
    const fs::path dir = sharedFolder(comm, "bed-share-bad");
    if (comm.rank() == 0) {
        // The last row is rank (3 % P)'s alone.
        test::writeText(dir / "state.csv",
                        "x,y,z,radius\n0,0,0,0.1\n1,0,0,0.1\n2,0,0,0.1\n3,0,nan,0.1\n");
    }
    comm.maxOf(0.0);
    try {
        readBedShare(dir / "state.csv", comm);
        FAIL() << "no error on rank " << comm.rank();
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("state.csv:5:"), std::string::npos) << message;
        EXPECT_NE(message.find("finite"), std::string::npos) << message;
    }
}

// A compressed bed's share is the rank's own particles: no ghost, no other rank's.
TEST(MpiBedShare, TheHeatShareOfARunIsTheRanksOwnParticles) {
    const Communicator comm;
    const Particles bed = shareBed();
    DistributedDem run(bed, test::floorAtZero(), {Material{}},
                       test::smallBedSettings(kShareRadius));
    run.solver().run(20);
    const BedView view(run);
    const Particles share = view.heatShare();
    EXPECT_EQ(share.size(), run.particles().localCount());
    EXPECT_EQ(test::totalOver(comm, share.size()), bed.size());
    if (comm.size() > 1) {
        EXPECT_LT(share.size(), bed.size());
    }
    expectSameParticles(test::everyParticle(share, comm),
                        test::everyParticle(run.particles(), comm));
}

} // namespace
} // namespace tdem
