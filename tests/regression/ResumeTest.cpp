// Reliability: a run killed with SIGKILL (no chance to clean up) and continued with --resume ends
// in exactly the state of an uninterrupted run, bit for bit (same thread count); one killed
// before its first checkpoint starts again from the beginning.

#include "ShortRuns.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/Checkpoint.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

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
duration = 100.0
dt = 0.01
profile_times = [1.0, 50.0]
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
    const std::string command = "cd '" + dir.string() +
                                "' && '" TDEM_BINARY "' run case.toml -q -j 1" +
                                (resume ? " --resume" : "") + " >> log.txt 2>&1";
    return std::system(command.c_str());
}

/// Whether the run in `dir` has written a checkpoint in the middle of `stage` (a file with the
/// final name, so complete: the names are given by an atomic rename).
bool midStageCheckpoint(const fs::path& dir, const std::string& stage) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir / "out" / "checkpoints", error)) {
        if (entry.path().extension() != ".tdemckpt") {
            continue;
        }
        try {
            const tdem::CheckpointHeader header = tdem::readCheckpointHeader(entry.path());
            if (header.stage == stage && !header.progressValue("done")) {
                return true;
            }
        } catch (const tdem::Error&) {
            // pruned while being read
        }
    }
    return false;
}

/// Starts a run and SIGKILLs it as soon as it has a checkpoint in the middle of `stage`.
/// Returns false if the run finished before.
bool runAndKillWhen(const fs::path& dir, const std::string& stage) {
    const pid_t child = fork();
    if (child == 0) {
        if (chdir(dir.c_str()) != 0) {
            _exit(127);
        }
        std::freopen("log.txt", "a", stdout);
        std::freopen("log.txt", "a", stderr);
        execl(TDEM_BINARY, "tdem", "run", "case.toml", "-q", "-j", "1",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    for (;;) {
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) {
            return false;
        }
        if (midStageCheckpoint(dir, stage)) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

/// Runs `case_text` whole, and again killed at a checkpoint in the middle of `stage` and resumed;
/// each of `files` (under out/) must come out the same.
void expectResumedRunMatches(const std::string& case_text, const std::string& stage,
                             const std::vector<std::string>& files) {
    const fs::path root =
        fs::temp_directory_path() / ("tdem-resume-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(std::hash<std::string>{}(case_text + stage)));
    fs::remove_all(root);
    const fs::path whole = root / "whole";
    const fs::path killed = root / "killed";
    for (const fs::path& dir : {whole, killed}) {
        fs::create_directories(dir);
        std::ofstream(dir / "case.toml") << case_text;
    }
    ASSERT_EQ(runTdem(whole, false), 0) << slurp(whole / "log.txt");

    const bool was_killed = runAndKillWhen(killed, stage);
    EXPECT_TRUE(was_killed) << "the run ended before a checkpoint in " << stage;
    ASSERT_EQ(runTdem(killed, true), 0) << slurp(killed / "log.txt");
    // It continued inside the stage (the checkpoint could be a later one of the same stage).
    EXPECT_NE(slurp(killed / "log.txt").find("(stage " + stage + " unfinished"), std::string::npos)
        << slurp(killed / "log.txt");

    for (const std::string& file : files) {
        const std::string expected = slurp(whole / "out" / file);
        ASSERT_FALSE(expected.empty()) << file;
        EXPECT_EQ(slurp(killed / "out" / file), expected) << file << " differs after the resume";
    }
    fs::remove_all(root);
}

class KillAndResume : public ::testing::TestWithParam<const char*> {};

TEST_P(KillAndResume, FinalStateEqualsAnUninterruptedRunBitForBit) {
    expectResumedRunMatches(kCase, GetParam(),
                            {"settle/state.csv", "compress/plate.csv", "compress/p0.03/state.csv",
                             "compress/p0.1/state.csv", "heat/p0.03/profile.csv",
                             "heat/p0.1/state.csv", "heat/p0.1/profile.csv"});
}

// Heat coupled to the moving bed: its books (heat.csv, every 100 heat steps, and the totals in
// summary.json) go on from the checkpoint's, rather than starting again at the resume.
TEST(KillAndResume, CoupledHeatBooksContinueFromTheCheckpoint) {
    std::string coupled = kCase;
    const std::size_t heat = coupled.find("[heat]");
    const std::size_t output = coupled.find("[output]");
    coupled.replace(heat, output - heat, R"([heat]
coupled = true
every_n_steps = 2
bottom_temperature = 500.0
top_temperature = 400.0
initial_temperature = 300.0
)");
    expectResumedRunMatches(coupled, "compress",
                            {"heat/heat.csv", "heat/summary.json", "compress/p0.1/state.csv"});
}

// A requeued batch job killed before its first checkpoint (the default interval is 600 s) runs
// again with the same --resume: it is told there is no checkpoint and starts from the beginning,
// ending where a run without --resume ends. A first checkpoint cut short by the kill (its
// temporary name) is not a checkpoint.
TEST(ResumeWithoutACheckpoint, StartsFromTheBeginningAndSaysSo) {
    const fs::path root =
        fs::temp_directory_path() / ("tdem-resume-none-" + std::to_string(::getpid()));
    fs::remove_all(root);
    const fs::path fresh = root / "fresh";
    const fs::path requeued = root / "requeued";
    const fs::path cut_short =
        requeued / "out/checkpoints/checkpoint-00000000000000000417.tdemckpt";
    for (const fs::path& dir : {fresh, requeued}) {
        fs::create_directories(dir);
        std::ofstream(dir / "case.toml")
            << tdem::test::kShortRunCase << "[output]\ndir = \"out\"\n";
        std::ofstream(dir / "bed.csv") << tdem::test::kShortRunBed;
    }
    fs::create_directories(cut_short.parent_path());
    std::ofstream(cut_short.string() + ".tmp-4242") << "half a checkpoint";
    ASSERT_EQ(runTdem(fresh, false), 0) << slurp(fresh / "log.txt");

    ASSERT_EQ(runTdem(requeued, true), 0) << slurp(requeued / "log.txt");
    EXPECT_NE(slurp(requeued / "log.txt")
                  .find("--resume: no checkpoint in out/checkpoints yet; starting from the "
                        "beginning"),
              std::string::npos)
        << slurp(requeued / "log.txt");
    const std::string expected = slurp(fresh / "out/simulate/state.csv");
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(slurp(requeued / "out/simulate/state.csv"), expected);
    fs::remove_all(root);
}

// Killed while settling (after its first periodic checkpoint), while compressing (after the
// checkpoint of the first saved bed, or a periodic one), while heating (after the first bed).
INSTANTIATE_TEST_SUITE_P(Stages, KillAndResume, ::testing::Values("settle", "compress", "heat"),
                         [](const auto& test_info) { return std::string(test_info.param); });

} // namespace
