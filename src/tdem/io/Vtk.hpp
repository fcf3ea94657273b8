#pragma once

// ParaView output: one VTK XML PolyData file (.vtp) per frame, the particle centres as points
// (and as vertices, so ParaView draws them without a filter), with point data radius, velocity,
// angular_velocity, force, temperature, heat_flow and id; and a .pvd collection that lists the
// frames with their times. ASCII with 17 digits: exact, and readable by any XML tool. In ParaView,
// apply Glyph (sphere, scale by radius, factor 2) for spheres. A frame may instead be written in
// pieces (one .vtp per MPI rank, its own particles) with a .pvtp index that lists them: the form
// of ParaView's own parallel writer, so that no rank holds the whole bed for a frame.

#include "tdem/core/Particles.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

/// The .vtp text of the local particles at simulated time `time` [s] (stored as field TIME).
std::string vtpText(const Particles& particles, double time);

/// Writes vtpText atomically.
void writeVtp(const std::filesystem::path& file, const Particles& particles, double time);

/// The .pvtp text of a frame whose particles are those of the .vtp files `pieces` (vtpText;
/// paths relative to the .pvtp's folder), in the order given.
std::string pvtpText(const std::vector<std::string>& pieces);

/// One frame listed in a .pvd file.
struct VtkFrame {
    double time = 0.0; ///< [s]
    std::string file;  ///< the .vtp or .pvtp, relative to the .pvd's folder
};

/// The .pvd text listing `frames`.
std::string pvdText(const std::vector<VtkFrame>& frames);

/// The frames a .pvd text lists (pvdText's form), in its order; `source` names it in the error
/// thrown (tdem::Error) for a DataSet without a readable timestep and file.
std::vector<VtkFrame> pvdFrames(std::string_view text, const std::string& source);

/// A time series of frames in one folder: `<dir>/<name>_<000000>.vtp` and `<dir>/<name>.pvd`.
/// The .pvd is rewritten (atomically) after each frame, so it is valid while the run goes on and
/// after it is killed. A frame in pieces is `<dir>/<name>_<000000>.pvtp` naming its pieces
/// `<dir>/<name>_<000000>/<name>_<000000>_<piece>.vtp`, and the .pvd lists the .pvtp. Nothing is
/// written by the constructor, so each MPI rank may hold the series to write its pieces.
class VtkSeries {
public:
    /// The folder must exist.
    VtkSeries(std::filesystem::path dir, std::string name);

    /// Writes the next frame and rewrites the .pvd; returns the frame's path.
    std::filesystem::path append(const Particles& particles, double time);

    /// The folder of the next frame's pieces (the caller makes it).
    std::filesystem::path pieceFolder() const;
    /// Writes piece `piece` (>= 0) of the next frame: vtpText of `particles`, atomically, in
    /// pieceFolder(), which must exist. Returns its path.
    std::filesystem::path writePiece(int piece, const Particles& particles, double time) const;
    /// Adds the next frame as the index of its pieces 0 .. pieces - 1, which must all be written
    /// already: writes the .pvtp, then rewrites the .pvd. Returns the .pvtp's path.
    std::filesystem::path appendIndex(int pieces, double time);
    /// appendIndex() without writing anything: the series of a rank that writes its pieces but
    /// not the index keeps the frame count, so its next pieces go to the next frame.
    void countIndex(double time);

    /// For --resume: keeps the frames of an existing .pvd with time <= `time` (none if there
    /// is no .pvd yet), so appended frames continue the series. Returns how many were kept.
    std::size_t resumeAt(double time);
    /// Takes `frames` as the series so far (the frames another rank's resumeAt() kept): the next
    /// frame is numbered after the highest of their files' numbers.
    void continueWith(std::vector<VtkFrame> frames);

    const std::vector<VtkFrame>& frames() const noexcept { return m_frames; }
    std::filesystem::path pvdPath() const { return m_dir / (m_name + ".pvd"); }

private:
    /// "<name>_<000000>" of the next frame.
    std::string nextFrame() const;
    /// Lists the frame `file` and moves on to the next; rewrites the .pvd when `write`.
    void addFrame(double time, std::string file, bool write);

    std::filesystem::path m_dir;
    std::string m_name;
    std::vector<VtkFrame> m_frames;
    std::size_t m_next_index = 0;
};

} // namespace tdem
