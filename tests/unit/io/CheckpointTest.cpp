#include "tdem/io/Checkpoint.hpp"

#include "../ErrorMessage.hpp"
#include "TestFiles.hpp"
#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Insertion.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <random>

namespace tdem {
namespace {

constexpr double kCheckpointRadius = 1e-3;
constexpr double kCylinderRadius = 10e-3;
constexpr std::size_t kCount = 300;

// A soft, frictional, damped material: the Rayleigh time is ~1e-4 s, so a few hundred steps
// already move the bed through many contacts and neighbour-list rebuilds.
Material softMaterial() {
    Material m;
    m.youngs_modulus = 1e7;
    m.restitution = 0.5;
    m.friction = 0.5;
    return m;
}

/// A falling bed of random spheres with random initial velocities under a plate that moves
/// down into it. Not movable: the solver holds references to the particles and walls.
struct FallingBed {
    Particles particles;
    Walls walls;
    std::unique_ptr<DemSolver> solver;

    /// `for_restore`: without the first list and force pass (DemSolver::ForRestore).
    explicit FallingBed(std::size_t count = kCount, bool with_plate = true,
                        bool for_restore = false) {
        const double height = insertionHeight(count, kCheckpointRadius, kCylinderRadius, 0.3);
        insertRandomSpheres(particles, count, kCheckpointRadius, {kCylinderRadius, 0.0, height},
                            42);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> speed(-0.3, 0.3);
        for (Vec3& v : particles.velocity) {
            v = {speed(rng), speed(rng), speed(rng) - 0.2};
        }
        walls =
            cylinderContainer(kCylinderRadius, with_plate ? std::optional(height) : std::nullopt);
        if (with_plate) {
            std::get<PlaneWall>(walls.walls[2].shape).velocity = {0.0, 0.0, -0.5};
        }
        const Material m = softMaterial();
        DemSettings settings;
        settings.dt = 0.2 * rayleighTime(m, kCheckpointRadius);
        solver =
            for_restore
                ? std::make_unique<DemSolver>(particles, walls, std::vector<Material>{m}, settings,
                                              DemSolver::ForRestore{})
                : std::make_unique<DemSolver>(particles, walls, std::vector<Material>{m}, settings);
    }
    FallingBed(const FallingBed&) = delete;
    FallingBed& operator=(const FallingBed&) = delete;
};

template <class T>
std::string bytesOf(const std::vector<T>& a) {
    return {reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T)};
}

/// Every byte the next step depends on or produces: particle arrays, walls, clock, list.
std::vector<std::string> stateBytes(FallingBed& bed) {
    std::vector<std::string> state;
    bed.particles.forEachArray([&](const auto& array) { state.push_back(bytesOf(array)); });
    for (const Wall& wall : bed.walls.walls) {
        if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
            state.push_back(bytesOf(std::vector<Vec3>{plane->point, plane->velocity}));
        }
        state.push_back(bytesOf(std::vector<Vec3>{wall.force}));
    }
    const DemSolver& s = *bed.solver;
    state.push_back(bytesOf(std::vector<double>{s.time()}));
    state.push_back(std::to_string(s.stepCount()) + " " + std::to_string(s.neighbors().builds()));
    const NeighborList& list = s.neighbors();
    state.push_back(bytesOf(list.row_start));
    state.push_back(bytesOf(list.neighbor));
    state.push_back(bytesOf(list.history));
    for (const auto& entries : list.walls) {
        state.push_back(bytesOf(entries.particle));
        state.push_back(bytesOf(entries.history));
    }
    return state;
}

/// Every part of two stateBytes() the same.
void expectSameState(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_TRUE(a[k] == b[k]) << "state part " << k << " differs";
    }
}

CheckpointHeader sampleHeader() {
    return {"compress",
            {{"next_target", 3.0}, {"stage_start_time", 0.125}},
            "[material]\ndensity = 2500.0\n",
            "mt19937_64 12345"};
}

using test::expectContains;
using test::messageOf;

// FNV-1a 64 as its definition gives it (offset basis and prime from the FNV reference), written
// here independently of the reader to re-seal a file the tests patch on purpose.
std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const unsigned char c : bytes) {
        h = (h ^ c) * 0x100000001b3ull;
    }
    return h;
}

void reseal(std::string& bytes) {
    const std::uint64_t checksum = fnv1a(std::string_view(bytes).substr(28));
    std::memcpy(bytes.data() + 20, &checksum, 8);
}

TEST(Checkpoint, ContinuesBitForBitAcrossRebuildsWithAMovingPlate) {
    test::TempDir dir("checkpoint-exact");
    const auto path = dir / "bed.tdemckpt";
    FallingBed run;
    run.solver->run(600);
    writeCheckpoint(path, sampleHeader(), *run.solver);
    const std::size_t builds_at_checkpoint = run.solver->neighbors().builds();
    // The plate has been pressing for a while, so its contacts carry tangential history.
    double plate_spring = 0.0;
    for (const TangentialHistory& h : run.solver->neighbors().walls[2].history) {
        plate_spring += norm(h.spring_force);
    }
    ASSERT_GT(plate_spring, 0.0);
    ASSERT_GT(norm(run.walls.walls[2].force), 0.0);
    run.solver->run(300);
    const std::vector<std::string> a = stateBytes(run);

    FallingBed resumed;
    const CheckpointHeader header = restoreCheckpoint(path, *resumed.solver);
    EXPECT_EQ(resumed.solver->stepCount(), 600u);
    resumed.solver->run(300);
    const std::vector<std::string> b = stateBytes(resumed);

    // The continuation crosses several rebuilds (skin 0.2 mm, particles at ~0.3 m/s).
    EXPECT_GT(run.solver->neighbors().builds(), builds_at_checkpoint + 3);
    expectSameState(a, b);
    EXPECT_EQ(header.stage, "compress");
    EXPECT_EQ(header.progressValue("next_target"), 3.0);
    EXPECT_EQ(header.progressValue("stage_start_time"), 0.125);
    EXPECT_FALSE(header.progressValue("missing").has_value());
    EXPECT_EQ(header.case_toml, sampleHeader().case_toml);
    EXPECT_EQ(header.rng_state, "mt19937_64 12345");
}

TEST(Checkpoint, ASolverMadeForRestoreContinuesBitForBit) {
    // A distributed resume restores into a solver made without its first list and force pass:
    // the checkpoint's replace them, so it continues as the run that wrote the checkpoint.
    FallingBed unlisted(kCount, true, true);
    EXPECT_EQ(unlisted.solver->neighbors().builds(), 0u);
    FallingBed run;
    run.solver->run(300);
    test::TempDir dir("checkpoint-for-restore");
    writeCheckpoint(dir / "bed.tdemckpt", sampleHeader(), *run.solver);
    restoreCheckpoint(dir / "bed.tdemckpt", *unlisted.solver);
    run.solver->run(200);
    unlisted.solver->run(200);
    expectSameState(stateBytes(run), stateBytes(unlisted));
}

TEST(Checkpoint, ParticlesAndWallsAloneDoNotContinueExactly) {
    // Why the list is saved: restoring only the particles and walls and rebuilding the list
    // (what refresh() does) loses the contacts' tangential histories, and the runs part.
    FallingBed run;
    run.solver->run(400);
    FallingBed copy;
    copy.particles = run.particles;
    copy.walls.walls = run.walls.walls;
    copy.solver->refresh();
    run.solver->run(300);
    copy.solver->run(300);
    EXPECT_NE(bytesOf(run.particles.position), bytesOf(copy.particles.position));
}

class CheckpointFile : public ::testing::Test {
protected:
    void SetUp() override {
        bed.solver->run(50);
        writeCheckpoint(path, sampleHeader(), *bed.solver);
        bytes = test::readText(path);
    }
    std::string readError(const std::string& content) {
        const auto bad = dir / "bad.tdemckpt";
        test::writeText(bad, content);
        return messageOf([&] { readCheckpointHeader(bad); });
    }
    std::size_t offsetOf(const char* tag) const { return bytes.find(tag, 28); }

    test::TempDir dir{"checkpoint-file"};
    std::filesystem::path path = dir / "bed.tdemckpt";
    FallingBed bed;
    std::string bytes;
};

TEST_F(CheckpointFile, TruncationNamesTheSection) {
    EXPECT_EQ(readCheckpointHeader(path).stage, "compress");
    const struct {
        std::size_t cut;
        const char* section;
    } cuts[] = {{20, "fixed header"},
                {offsetOf("HEAD") + 6, "section 'header'"},
                {offsetOf("PART") + 1000, "section 'particles'"},
                {offsetOf("WALL") + 30, "section 'walls'"},
                {offsetOf("NBRS") + 64, "section 'neighbour list'"},
                {bytes.size() - 2, "section 'end'"}};
    for (const auto& c : cuts) {
        const std::string message = readError(bytes.substr(0, c.cut));
        expectContains(message, "truncated");
        expectContains(message, c.section);
        expectContains(message, "bad.tdemckpt");
    }
}

TEST_F(CheckpointFile, FlippedByteFailsTheChecksum) {
    std::string flipped = bytes;
    flipped[offsetOf("PART") + 500] ^= 0x10;
    expectContains(readError(flipped), "checksum mismatch");
}

TEST_F(CheckpointFile, WrongMagicAndVersion) {
    std::string wrong = bytes;
    wrong[0] = 'X';
    expectContains(readError(wrong), "not a tdem checkpoint");
    expectContains(readError("x = 1\n"), "not a tdem checkpoint");
    std::string future = bytes;
    const std::uint32_t version = 3;
    std::memcpy(future.data() + 8, &version, 4);
    const std::string message = readError(future);
    expectContains(message, "unsupported checkpoint version 3");
    expectContains(message, "reads version 2");
}

TEST_F(CheckpointFile, InconsistentSizesAndAbsurdCounts) {
    expectContains(readError(bytes + "x"), "sizes inconsistent");
    // A stage-name length of 2^60 with a valid checksum: refused before any allocation.
    std::string absurd = bytes;
    const std::uint64_t huge = 1ull << 60;
    std::memcpy(absurd.data() + 28 + 4, &huge, 8);
    reseal(absurd);
    const std::string message = readError(absurd);
    expectContains(message, "stage name: count 1152921504606846976");
    expectContains(message, "does not fit");
    // A neighbour index out of range, sealed: the structure check catches it.
    std::string bad_index = bytes;
    const std::size_t neighbours = bytes.find("NBRS", 28) + 4 + 8 + 8 + 12 + 4 * (kCount + 1) + 12;
    const std::uint32_t out_of_range = 100000;
    std::memcpy(bad_index.data() + neighbours, &out_of_range, 4);
    reseal(bad_index);
    expectContains(readError(bad_index), "names particle 100000");
}

TEST_F(CheckpointFile, RestoreRefusesAnotherCase) {
    FallingBed fewer(kCount - 1);
    const Particles before = fewer.particles;
    expectContains(messageOf([&] { restoreCheckpoint(path, *fewer.solver); }),
                   "holds 300 particles, the solver 299");
    EXPECT_EQ(bytesOf(fewer.particles.position), bytesOf(before.position)); // untouched
    FallingBed no_plate(kCount, false);
    expectContains(messageOf([&] { restoreCheckpoint(path, *no_plate.solver); }),
                   "holds 3 walls, the solver 2");
}

TEST_F(CheckpointFile, FailedWriteKeepsThePreviousCheckpoint) {
    // A folder where the temporary file goes makes the write fail, even for root.
    std::filesystem::create_directories(temporaryPathFor(path) / "blocker");
    bed.solver->run(10);
    const std::string message =
        messageOf([&] { writeCheckpoint(path, sampleHeader(), *bed.solver); });
    expectContains(message, path.string());
    expectContains(message, "cannot write");
    EXPECT_EQ(test::readText(path), bytes);
    EXPECT_EQ(readCheckpointHeader(path).stage, "compress");
    expectContains(
        messageOf([&] { writeCheckpoint(dir / "missing" / "c.tdemckpt", {}, *bed.solver); }),
        "cannot write");
}

TEST_F(CheckpointFile, NewestValidSkipsCorruptFilesAndPruneKeepsTheNewest) {
    const auto folder = dir / "run";
    std::filesystem::create_directories(folder);
    EXPECT_FALSE(newestValidCheckpoint(folder).has_value());
    EXPECT_FALSE(newestValidCheckpoint(dir / "absent").has_value());
    for (const std::uint64_t steps : {10u, 200u, 3000u}) {
        writeCheckpoint(checkpointPath(folder, steps), sampleHeader(), *bed.solver);
    }
    EXPECT_EQ(checkpointPath(folder, 200).filename(), "checkpoint-00000000000000000200.tdemckpt");
    test::writeText(folder / "notes.txt", "not a checkpoint");
    std::string corrupt = bytes;
    corrupt[100] ^= 1;
    test::writeText(checkpointPath(folder, 3000), corrupt);
    std::vector<std::string> warnings;
    const auto newest = newestValidCheckpoint(
        folder, [&](const std::filesystem::path& file, const std::string& why) {
            warnings.push_back(file.filename().string() + ": " + why);
        });
    ASSERT_TRUE(newest.has_value());
    EXPECT_EQ(*newest, checkpointPath(folder, 200));
    ASSERT_EQ(warnings.size(), 1u);
    expectContains(warnings[0], "checkpoint-00000000000000003000.tdemckpt");
    expectContains(warnings[0], "checksum mismatch");

    pruneCheckpoints(folder, 2);
    EXPECT_FALSE(std::filesystem::exists(checkpointPath(folder, 10)));
    EXPECT_TRUE(std::filesystem::exists(checkpointPath(folder, 200)));
    EXPECT_TRUE(std::filesystem::exists(checkpointPath(folder, 3000)));
    EXPECT_TRUE(std::filesystem::exists(folder / "notes.txt"));
}

} // namespace
} // namespace tdem
