#include "tdem/io/AtomicFile.hpp"

#include "TestFiles.hpp"
#include "tdem/core/Error.hpp"

#include <gtest/gtest.h>
#include <ostream>
#include <stdexcept>

namespace tdem {
namespace {

std::size_t filesIn(const std::filesystem::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++n;
    }
    return n;
}

TEST(AtomicFile, WritesAndReplaces) {
    test::TempDir dir("atomic-write");
    const auto path = dir / "a.txt";
    writeFileAtomic(path, "first\n");
    EXPECT_EQ(test::readText(path), "first\n");
    writeFileAtomic(path, [](std::ostream& out) { out << "second " << 2 << "\n"; });
    EXPECT_EQ(test::readText(path), "second 2\n");
    EXPECT_EQ(filesIn(dir.path()), 1u); // no temporary left behind
}

TEST(AtomicFile, UnwritableFolderThrowsAndLeavesNothing) {
    // A path under a regular file cannot be created even by root (ENOTDIR), unlike a folder
    // without write permission, so this fails the same way whoever runs the tests.
    test::TempDir dir("atomic-unwritable");
    const auto blocker = dir / "not-a-folder";
    test::writeText(blocker, "x");
    const auto target = blocker / "state.csv";
    try {
        writeFileAtomic(target, "data");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.context().file, target.string());
        EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
    }
    EXPECT_EQ(filesIn(dir.path()), 1u);
    EXPECT_EQ(test::readText(blocker), "x");
}

TEST(AtomicFile, FailedWriteKeepsTheEarlierFileIntact) {
    test::TempDir dir("atomic-failed");
    const auto path = dir / "summary.json";
    writeFileAtomic(path, "{\"complete\": true}\n");
    EXPECT_THROW(writeFileAtomic(path,
                                 [](std::ostream& out) {
                                     out << "{\"half\": ";
                                     throw std::runtime_error("simulated crash mid-write");
                                 }),
                 std::runtime_error);
    EXPECT_EQ(test::readText(path), "{\"complete\": true}\n");
    EXPECT_EQ(filesIn(dir.path()), 1u);
    EXPECT_FALSE(std::filesystem::exists(temporaryPathFor(path)));
}

TEST(AtomicFile, TemporaryNameIsBesideTheTarget) {
    const auto temporary = temporaryPathFor("/out/heat/profile.csv");
    EXPECT_EQ(temporary.parent_path(), "/out/heat");
    EXPECT_EQ(temporary.filename().string(), "profile.csv.tmp-" + std::to_string(::getpid()));
}

} // namespace
} // namespace tdem
