#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace tdem {

/// Wall-clock seconds since `start` (the summaries' wall_time_s).
inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Progress of a long stage on stderr: stage, simulated time, percent, ETA, steps per second.
/// On a terminal one line is rewritten in place; otherwise a plain line is printed every
/// `plain_interval_s` seconds (logs stay readable). Quiet mode prints nothing.
class Progress {
public:
    explicit Progress(bool quiet = false, double plain_interval_s = 10.0);

    void start(std::string stage, double end_time);
    /// `fraction` in [0, 1] of the stage done (from simulated time or from a pressure target).
    void update(double sim_time, std::uint64_t steps, double fraction);
    void finish(const std::string& how);

private:
    using Clock = std::chrono::steady_clock;
    bool m_quiet;
    bool m_terminal;
    double m_plain_interval_s;
    std::string m_stage;
    double m_end_time = 0.0;
    Clock::time_point m_start;
    Clock::time_point m_last_print;
    std::uint64_t m_start_steps = 0;
    bool m_have_start_steps = false;
    std::uint64_t m_last_steps = 0;
};

} // namespace tdem
