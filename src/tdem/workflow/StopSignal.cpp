#include "tdem/workflow/StopSignal.hpp"

#include <atomic>
#include <csignal>
#include <fmt/core.h>

namespace tdem {

namespace {

// A lock-free atomic may be written from a signal handler (C++17 [support.signal]) and is seen
// by the thread that polls it, whichever thread the kernel ran the handler on.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

void recordStopSignal(int signal) {
    g_stop_signal.store(signal, std::memory_order_relaxed);
}

} // namespace

void installStopSignalHandlers() {
    std::signal(SIGTERM, recordStopSignal);
    std::signal(SIGINT, recordStopSignal);
}

StopSignalScope::StopSignalScope()
    : m_previous_term(std::signal(SIGTERM, recordStopSignal)),
      m_previous_int(std::signal(SIGINT, recordStopSignal)) {
    g_stop_signal.store(0, std::memory_order_relaxed);
}

StopSignalScope::~StopSignalScope() {
    std::signal(SIGTERM, m_previous_term == SIG_ERR ? SIG_DFL : m_previous_term);
    std::signal(SIGINT, m_previous_int == SIG_ERR ? SIG_DFL : m_previous_int);
    g_stop_signal.store(0, std::memory_order_relaxed);
}

int pendingStopSignal() noexcept {
    return g_stop_signal.load(std::memory_order_relaxed);
}

std::string stopSignalName(int signal) {
    switch (signal) {
    case SIGTERM:
        return "SIGTERM";
    case SIGINT:
        return "SIGINT";
    default:
        return fmt::format("signal {}", signal);
    }
}

void stopIfRequested(std::string_view where) {
    if (const int signal = pendingStopSignal(); signal != 0) {
        throw StopRequested(signal, fmt::format("{}: stopped in {}, which keeps no checkpoint "
                                                "midway; resume with --resume from the last one",
                                                stopSignalName(signal), where));
    }
}

} // namespace tdem
