#pragma once

// Checkpoints that continue a run bit for bit (docs/reliability.md has the byte layout).
//
// A checkpoint holds everything DemSolver::step() reads: every Particles array (forEachArray),
// the walls (shape, motion, material, load), the clock, and the neighbour list with its contact
// histories and the reference positions its rebuild test compares against. Saving the list
// rather than rebuilding it on restore is what makes the continuation exact: a fresh build would
// list other pairs (and order zero contributions differently), and would move the next rebuild
// to another step. Forces and torques are saved too, so the first kick after a restore uses the
// same numbers as the run that wrote the file, and restoring recomputes nothing.
//
// Files are written atomically (io/AtomicFile) and checked on read: magic, version, payload size,
// FNV-1a 64 checksum, then every count and cross-reference; any fault is a tdem::Error naming
// the file and what is wrong.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tdem {

class DemSolver;

/// Format version written now; a reader accepts only this one (the layout has no optional parts).
inline constexpr std::uint32_t kCheckpointVersion = 2;
/// File name ending that newestValidCheckpoint() looks for.
inline constexpr std::string_view kCheckpointExtension = ".tdemckpt";

/// A stage's progress as named numbers, e.g. {"start_step", 12000}; order is kept. The stages'
/// typed progress structs (workflow/stages/) are the only places that spell the names.
using CheckpointValues = std::vector<std::pair<std::string, double>>;

/// What the pipeline stores beside the solver state.
struct CheckpointHeader {
    std::string stage;         ///< the stage that was running, e.g. "compress"
    CheckpointValues progress; ///< that stage's progress (and coupled heat's books)
    std::string case_toml;     ///< the resolved case, so a resume can check it is the same case
    std::string rng_state;     ///< a random generator's state as text, empty if none

    /// The value stored under `key`, if any.
    std::optional<double> progressValue(std::string_view key) const;
};

/// Writes the solver's state and `header` to `path` atomically: a failed write throws
/// tdem::Error and leaves an earlier file at `path` untouched. The folder must exist.
void writeCheckpoint(const std::filesystem::path& path, const CheckpointHeader& header,
                     const DemSolver& solver);

/// Reads and fully verifies a checkpoint (checksum and structure), returning its header.
CheckpointHeader readCheckpointHeader(const std::filesystem::path& path);

/// Puts the state in `path` into `solver`, which must have been built from the same case (same
/// particle count, walls by name and shape, materials, dt, gravity and skin; else tdem::Error and
/// the solver is unchanged). Nothing is recomputed: the next step() continues the saved run
/// exactly. Returns the header.
CheckpointHeader restoreCheckpoint(const std::filesystem::path& path, DemSolver& solver);

/// `folder/checkpoint-<steps, 20 digits>.tdemckpt`: names that sort in step order.
std::filesystem::path checkpointPath(const std::filesystem::path& folder, std::uint64_t steps);

/// Called with a file that was skipped and why.
using CheckpointWarning = std::function<void(const std::filesystem::path&, const std::string&)>;

/// The checkpoint in `folder` (files ending in kCheckpointExtension) with the greatest name that
/// reads back whole; corrupt or truncated ones are skipped, each reported to `warn`. nullopt if
/// the folder holds none or does not exist.
std::optional<std::filesystem::path> newestValidCheckpoint(const std::filesystem::path& folder,
                                                           const CheckpointWarning& warn = {});

/// Removes all but the `keep` greatest-named checkpoints in `folder` (keep >= 1: the newest one
/// is never removed). Keep two so that a newest file damaged later still leaves one to resume.
void pruneCheckpoints(const std::filesystem::path& folder, std::size_t keep);

} // namespace tdem
