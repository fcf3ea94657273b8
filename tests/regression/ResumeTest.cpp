// Reliability: a run killed with SIGKILL (no chance to clean up) and continued with --resume ends
// in exactly the state of an uninterrupted run, bit for bit (same thread count).

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"([material]
youngs_modulus = 5.0e8
[container]
radius = 0.01
height = 0.1
[particles]
count = 150
radius = 0.002
seed = 5
[settle]
max_time = 0.5
min_time = 0.05
kinetic_energy_per_particle = 1.0e-8
[compress]
plate_speed = 0.02
target_pressures = [0.3e4, 1e4]
[heat]
duration = 10.0
dt = 0.01
profile_times = [1.0, 5.0]
[output]
dir = "out"
checkpoint_interval = 0.2
)";

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

int runTdem(const fs::path& dir, bool resume) {
    const std::string command = "cd '" + dir.string() + "' && '" TDEM_BINARY "' run case.toml -q -j 1" +
                                (resume ? " --resume" : "") + " >> log.txt 2>&1";
    return std::system(command.c_str());
}

/// Whether `marker` (relative to the run folder) exists; for the checkpoint folder, whether it
/// holds a finished checkpoint (a file with the final name, not a temporary one).
bool present(const fs::path& dir, const fs::path& marker) {
    if (marker.filename() != "checkpoints") {
        return fs::exists(dir / marker);
    }
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir / marker, error)) {
        if (entry.path().extension() == ".tdemckpt") {
            return true;
        }
    }
    return false;
}

/// Starts a run and SIGKILLs it as soon as `marker` is present. Returns false if the run
/// finished before.
bool runAndKillWhen(const fs::path& dir, const fs::path& marker) {
    const pid_t child = fork();
    if (child == 0) {
        if (chdir(dir.c_str()) != 0) {
            _exit(127);
        }
        std::freopen("log.txt", "a", stdout);
        std::freopen("log.txt", "a", stderr);
        execl(TDEM_BINARY, "tdem", "run", "case.toml", "-q", "-j", "1", static_cast<char*>(nullptr));
        _exit(127);
    }
    for (;;) {
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) {
            return false;
        }
        if (present(dir, marker)) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

class KillAndResume : public ::testing::TestWithParam<const char*> {};

TEST_P(KillAndResume, FinalStateEqualsAnUninterruptedRunBitForBit) {
    const fs::path root =
        fs::temp_directory_path() / ("tdem-resume-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(std::hash<std::string>{}(GetParam())));
    fs::remove_all(root);
    const fs::path whole = root / "whole";
    const fs::path killed = root / "killed";
    for (const fs::path& dir : {whole, killed}) {
        fs::create_directories(dir);
        std::ofstream(dir / "case.toml") << kCase;
    }
    ASSERT_EQ(runTdem(whole, false), 0) << slurp(whole / "log.txt");

    const bool was_killed = runAndKillWhen(killed, GetParam());
    EXPECT_TRUE(was_killed) << "the run ended before " << GetParam() << " appeared";
    ASSERT_EQ(runTdem(killed, true), 0) << slurp(killed / "log.txt");

    for (const char* file : {"settle/state.csv", "compress/plate.csv", "compress/p0.1/state.csv",
                             "heat/p0.1/state.csv", "heat/p0.1/profile.csv"}) {
        const std::string expected = slurp(whole / "out" / file);
        ASSERT_FALSE(expected.empty()) << file;
        EXPECT_EQ(slurp(killed / "out" / file), expected) << file << " differs after the resume";
    }
    fs::remove_all(root);
}

// Killed while settling (after its first periodic checkpoint), while compressing, while heating.
INSTANTIATE_TEST_SUITE_P(Stages, KillAndResume,
                         ::testing::Values("out/checkpoints", "out/compress", "out/heat"),
                         [](const auto& test_info) {
                             const std::string marker = test_info.param;
                             return marker.substr(marker.find('/') + 1);
                         });

} // namespace
