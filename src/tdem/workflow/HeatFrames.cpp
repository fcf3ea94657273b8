#include "tdem/workflow/HeatFrames.hpp"

#include "tdem/parallel/Communicator.hpp"
#include "tdem/workflow/BedView.hpp"

#include <algorithm>

namespace tdem {

HeatFrames::HeatFrames(const OutputConfig& output, const std::filesystem::path& dir,
                       const DistributedHeat* distributed)
    : m_output(dir, framesOf(output), Communicator().rank() == 0), m_distributed(distributed) {}

void HeatFrames::write(const Particles& mine, std::span<const double> temperature, double time) {
    if (m_output.frames() == Frames::none || m_last_time == time) {
        return;
    }
    m_last_time = time;
    const Communicator comm;
    if (m_output.frames() == Frames::one_file && m_distributed != nullptr) {
        const Particles whole = m_distributed->bedOnRoot(temperature);
        onFirstRank(comm, [&] { m_output.frame(whole, time); });
        return;
    }
    // This rank's own particles as they are now: the bed's fields with these temperatures.
    Particles now = mine;
    std::copy(temperature.begin(), temperature.end(), now.temperature.begin());
    if (m_output.frames() == Frames::pieces) {
        m_output.framePieces(comm, now, time);
    } else {
        m_output.frame(now, time);
    }
}

} // namespace tdem
