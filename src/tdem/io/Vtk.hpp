#pragma once

// ParaView output: one VTK XML PolyData file (.vtp) per frame, the particle centres as points
// (and as vertices, so ParaView draws them without a filter), with point data radius, velocity,
// angular_velocity, force, temperature, heat_flow and id; and a .pvd collection that lists the
// frames with their times. ASCII with 17 digits: exact, and readable by any XML tool. In ParaView,
// apply Glyph (sphere, scale by radius, factor 2) for spheres.

#include "tdem/core/Particles.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tdem {

/// The .vtp text of the local particles at simulated time `time` [s] (stored as field TIME).
std::string vtpText(const Particles& particles, double time);

/// Writes vtpText atomically.
void writeVtp(const std::filesystem::path& file, const Particles& particles, double time);

/// One frame listed in a .pvd file.
struct VtkFrame {
    double time = 0.0; ///< [s]
    std::string file;  ///< the .vtp, relative to the .pvd's folder
};

/// The .pvd text listing `frames`.
std::string pvdText(const std::vector<VtkFrame>& frames);

/// A time series of frames in one folder: `<dir>/<name>_<000000>.vtp` and `<dir>/<name>.pvd`.
/// The .pvd is rewritten (atomically) after each frame, so it is valid while the run goes on and
/// after it is killed.
class VtkSeries {
public:
    /// The folder must exist.
    VtkSeries(std::filesystem::path dir, std::string name);

    /// Writes the next frame and rewrites the .pvd; returns the frame's path.
    std::filesystem::path append(const Particles& particles, double time);

    /// For --resume: keeps the frames of an existing .pvd with time <= `time` (none if there
    /// is no .pvd yet), so appended frames continue the series. Returns how many were kept.
    std::size_t resumeAt(double time);

    const std::vector<VtkFrame>& frames() const noexcept { return m_frames; }
    std::filesystem::path pvdPath() const { return m_dir / (m_name + ".pvd"); }

private:
    std::filesystem::path m_dir;
    std::string m_name;
    std::vector<VtkFrame> m_frames;
    std::size_t m_next_index = 0;
};

} // namespace tdem
