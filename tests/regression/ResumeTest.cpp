// Reliability: a run killed with SIGKILL (no chance to clean up), or stopped by SIGTERM (a batch
// system's time limit: it checkpoints and exits), and continued with --resume ends in exactly the
// state of an uninterrupted run, bit for bit (same thread count); one killed before its first
// checkpoint starts again from the beginning.

#include "ShortRuns.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/Checkpoint.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <optional>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"([material]
youngs_modulus = 1.0e8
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
kinetic_energy_per_particle = 1.0e-7
[compress]
plate_speed = 0.05
target_pressures = [0.3e4, 1e4]
[heat]
duration = 100.0
dt = 0.01
profile_times = [1.0, 50.0]
[output]
dir = "out"
checkpoint_steps = 2000
)";

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

int runTdem(const fs::path& dir, bool resume) {
    const std::string command = "cd '" + dir.string() +
                                "' && '" TDEM_BINARY "' run case.toml -q -j 1 --no-plots" +
                                (resume ? " --resume" : "") + " >> log.txt 2>&1";
    return std::system(command.c_str());
}

/// Whether the run in `dir` has written a checkpoint whose header is `wanted` (a file with the
/// final name, so complete: the names are given by an atomic rename).
bool anyCheckpoint(const fs::path& dir,
                   const std::function<bool(const tdem::CheckpointHeader&)>& wanted) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir / "out" / "checkpoints", error)) {
        if (entry.path().extension() != ".tdemckpt") {
            continue;
        }
        try {
            if (wanted(tdem::readCheckpointHeader(entry.path()))) {
                return true;
            }
        } catch (const tdem::Error&) {
            // pruned while being read
        }
    }
    return false;
}

/// Whether the run in `dir` has written a checkpoint of `stage`, in its middle or at its end.
bool stageCheckpoint(const fs::path& dir, const std::string& stage, bool finished) {
    return anyCheckpoint(dir, [&](const tdem::CheckpointHeader& header) {
        return header.stage == stage && header.progressValue("done").has_value() == finished;
    });
}

bool midStageCheckpoint(const fs::path& dir, const std::string& stage) {
    return stageCheckpoint(dir, stage, false);
}

/// Starts a run in `dir` and sends it `signal` as soon as `ready(dir)`; then waits for it.
/// Returns its wait status, or nothing if the run ended before.
std::optional<int> runAndSignalWhen(const fs::path& dir, int signal,
                                    const std::function<bool(const fs::path&)>& ready) {
    const pid_t child = fork();
    if (child == 0) {
        if (chdir(dir.c_str()) != 0) {
            _exit(127);
        }
        std::freopen("log.txt", "a", stdout);
        std::freopen("log.txt", "a", stderr);
        execl(TDEM_BINARY, "tdem", "run", "case.toml", "-q", "-j", "1", "--no-plots",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    for (;;) {
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) {
            return std::nullopt;
        }
        if (ready(dir)) {
            kill(child, signal);
            waitpid(child, &status, 0);
            return status;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

/// SIGKILLs the run as soon as it has a checkpoint in the middle of `stage`. Returns false if the
/// run finished before.
bool runAndKillWhen(const fs::path& dir, const std::string& stage) {
    return runAndSignalWhen(dir, SIGKILL,
                            [&](const fs::path& d) { return midStageCheckpoint(d, stage); })
        .has_value();
}

/// How a run is cut short: the stage it must go on inside after the resume, and what stops it
/// (empty: killed at a checkpoint in the middle of that stage); returns false if the run ended
/// first.
struct Interruption {
    std::string stage;
    std::function<bool(const fs::path&)> interrupt;
};

/// Runs `case_text` whole once, and again for each interruption: stopped, then resumed; each run
/// must go on inside its stage, and each of `files` (under out/) must come out as the whole run's.
void expectResumedRunsMatch(const std::string& case_text,
                            const std::vector<Interruption>& interruptions,
                            const std::vector<std::string>& files) {
    const fs::path root =
        fs::temp_directory_path() / ("tdem-resume-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(std::hash<std::string>{}(case_text)));
    fs::remove_all(root);
    const auto makeRunDir = [&](const std::string& name) {
        fs::create_directories(root / name);
        std::ofstream(root / name / "case.toml") << case_text;
        return root / name;
    };
    const fs::path whole = makeRunDir("whole");
    ASSERT_EQ(runTdem(whole, false), 0) << slurp(whole / "log.txt");

    for (const Interruption& cut : interruptions) {
        SCOPED_TRACE("interrupted in " + cut.stage);
        const fs::path killed = makeRunDir("killed-" + cut.stage);
        const bool was_killed =
            cut.interrupt ? cut.interrupt(killed) : runAndKillWhen(killed, cut.stage);
        EXPECT_TRUE(was_killed) << "the run ended before a checkpoint in " << cut.stage;
        ASSERT_EQ(runTdem(killed, true), 0) << slurp(killed / "log.txt");
        // It continued inside the stage (the checkpoint could be a later one of the same stage).
        EXPECT_NE(slurp(killed / "log.txt").find("(stage " + cut.stage + " unfinished"),
                  std::string::npos)
            << slurp(killed / "log.txt");
        for (const std::string& file : files) {
            const std::string expected = slurp(whole / "out" / file);
            ASSERT_FALSE(expected.empty()) << file;
            EXPECT_EQ(slurp(killed / "out" / file), expected)
                << file << " differs after the resume";
        }
    }
    fs::remove_all(root);
}

// Killed while settling (after its first periodic checkpoint), while compressing (after the
// checkpoint of the first saved bed, or a periodic one), while heating (after the first bed):
// three interrupted runs against one whole run.
TEST(KillAndResume, FinalStateEqualsAnUninterruptedRunBitForBitInEveryStage) {
    expectResumedRunsMatch(kCase, {{"settle", {}}, {"compress", {}}, {"heat", {}}},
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
    expectResumedRunsMatch(coupled, {{"compress", {}}},
                           {"heat/heat.csv", "heat/summary.json", "compress/p0.1/state.csv"});
}

// A batch system's time limit: SIGTERM mid-compression, with no periodic checkpoint due (the
// default interval, 600 s). The run writes one at its next safe point, says where, and exits
// 128 + 15 as a shell reports a process ended by SIGTERM; --resume continues from it.
TEST(KillAndResume, SigtermMidCompressionCheckpointsThenResumesBitForBit) {
    std::string sigterm_case = kCase;
    const std::string periodic = "checkpoint_steps = 2000\n";
    sigterm_case.erase(sigterm_case.find(periodic), periodic.size());
    const auto sigterm = [](const fs::path& dir) {
        // Settling's last checkpoint is written as compression begins.
        const std::optional<int> status = runAndSignalWhen(
            dir, SIGTERM, [](const fs::path& d) { return stageCheckpoint(d, "settle", true); });
        if (!status) {
            return false;
        }
        EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 128 + SIGTERM)
            << "wait status " << *status << "\n"
            << slurp(dir / "log.txt");
        const std::string log = slurp(dir / "log.txt");
        EXPECT_NE(log.find("tdem: SIGTERM: checkpoint written at compress step "),
                  std::string::npos)
            << log;
        EXPECT_NE(log.find("; resume with --resume\n"), std::string::npos) << log;
        EXPECT_TRUE(midStageCheckpoint(dir, "compress"));
        return true;
    };
    expectResumedRunsMatch(sigterm_case, {{"compress", sigterm}},
                           {"compress/plate.csv", "compress/p0.03/state.csv",
                            "compress/p0.1/state.csv", "heat/p0.1/profile.csv"});
}

// ParaView frames (output.vtk): the settle stage's series, a frame every 0.02 s, and the compress
// stage's, a frame per saved bed, end with the uninterrupted run's frames (the .pvd's times and
// files, and the files themselves): a resumed stage keeps the frames up to its checkpoint and
// numbers the next after them. Compression is killed after the checkpoint of its first saved bed,
// so that a frame is kept. The heat stage is left out (its frames start again with each bed,
// which a resume heats again from the start).
TEST(KillAndResume, ParaViewSeriesGoOnFromTheCheckpoint) {
    std::string frames_case = kCase;
    const std::size_t heat = frames_case.find("[heat]");
    frames_case.erase(heat, frames_case.find("[output]") - heat);
    frames_case += "vtk = true\nvtk_interval = 0.02\n";
    const auto after_first_bed = [](const fs::path& dir) {
        return runAndSignalWhen(
                   dir, SIGKILL,
                   [](const fs::path& d) {
                       return anyCheckpoint(d, [](const tdem::CheckpointHeader& header) {
                           return header.stage == "compress" && !header.progressValue("done") &&
                                  header.progressValue("targets_reached").value_or(0.0) >= 1.0;
                       });
                   })
            .has_value();
    };
    expectResumedRunsMatch(frames_case, {{"settle", {}}, {"compress", after_first_bed}},
                           {"settle/frames.pvd", "settle/frames_000005.vtp", "compress/frames.pvd",
                            "compress/frames_000001.vtp"});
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

} // namespace
