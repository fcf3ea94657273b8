// `cmake --install` and the plots switches, through the real command line on a small bed: an
// installed tdem plots with the script installed beside it (not the source tree's), and
// `--no-plots` or `output.plots = false` leave no PNG behind.

#include "ShortRuns.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <unistd.h>

namespace tdem {
namespace {

namespace fs = std::filesystem;

const std::string kInstallCase = std::string(test::kFallingBedCase) + "[output]\ndir = \"out\"\n";

bool havePythonMatplotlib() {
    static const bool available =
        std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
    return available;
}

std::size_t pngCount(const fs::path& dir) {
    std::size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        count += entry.path().extension() == ".png" ? 1 : 0;
    }
    return count;
}

std::string readAll(const fs::path& file) {
    std::ostringstream text;
    text << std::ifstream(file).rdbuf();
    return text.str();
}

class Plots : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("tdem-plots-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// Runs `tdem` (the given binary) on the case with `extra` arguments; returns its exit status.
    int run(const std::string& tdem, const std::string& case_text, const std::string& extra) {
        std::ofstream(m_dir / "case.toml") << case_text;
        const std::string command = "cd '" + m_dir.string() + "' && '" + tdem +
                                    "' run case.toml -j 1 " + extra + " > log.txt 2>&1";
        return std::system(command.c_str());
    }
    std::string log() const { return readAll(m_dir / "log.txt"); }

    fs::path m_dir;
};

TEST_F(Plots, NoPlotsFlagLeavesNoPng) {
    ASSERT_EQ(run(TDEM_BINARY, kInstallCase, "--no-plots"), 0) << log();
    EXPECT_TRUE(fs::exists(m_dir / "out" / "heat" / "summary.json") ||
                fs::exists(m_dir / "out" / "summary.json"));
    EXPECT_EQ(pngCount(m_dir / "out"), 0u);
    EXPECT_EQ(log().find("plotting with"), std::string::npos) << log();
}

TEST_F(Plots, OutputPlotsFalseLeavesNoPng) {
    ASSERT_EQ(run(TDEM_BINARY, std::string(kInstallCase) + "plots = false\n", ""), 0) << log();
    EXPECT_EQ(pngCount(m_dir / "out"), 0u);
    EXPECT_EQ(log().find("plotting with"), std::string::npos) << log();
}

TEST_F(Plots, InstalledTdemPlotsWithTheScriptInstalledBesideIt) {
    const fs::path prefix = m_dir / "prefix";
    const fs::path build = fs::path(TDEM_BINARY).parent_path();
    const std::string install = "cmake --install '" + build.string() + "' --prefix '" +
                                prefix.string() + "' > '" + (m_dir / "install.txt").string() +
                                "' 2>&1";
    ASSERT_EQ(std::system(install.c_str()), 0) << readAll(m_dir / "install.txt");
    const fs::path tdem = prefix / "bin" / "tdem";
    ASSERT_TRUE(fs::exists(tdem));
    ASSERT_TRUE(fs::exists(prefix / "share" / "tdem" / "cases" / "paper.toml"));
    ASSERT_EQ(run(tdem.string(), kInstallCase, ""), 0) << log();
    const std::string script = (prefix / "share" / "tdem" / "plot.py").string();
    EXPECT_NE(log().find("plotting with " + script), std::string::npos) << log();
    if (havePythonMatplotlib()) {
        EXPECT_GT(pngCount(m_dir / "out"), 0u) << log();
    }
}

} // namespace
} // namespace tdem
