#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace tdem {

/// A batch system ends a job at its time limit with SIGTERM and SIGKILLs it a little later; a
/// user stops a run with Ctrl-C (SIGINT). After installStopSignalHandlers() either signal only
/// records itself (all a handler may safely do); the run acts on it at its next safe point
/// (Checkpointer::safePoint writes a checkpoint there, docs/reliability.md) and throws
/// StopRequested, which `main` turns into a message and exit status 128 + signal, as shells and
/// GROMACS do. A second signal records itself again: the files are written under a temporary
/// name and renamed, so none is left half-written whenever the run ends.
void installStopSignalHandlers();

/// installStopSignalHandlers() for one run inside a host that has its own handlers (the Python
/// module: Python's SIGINT handler only records the signal for the interpreter, which does not run
/// while the GIL is released for a whole run, so Ctrl-C would wait for the run's end). Forgets any
/// signal a previous run left pending, and puts the host's handlers back when it ends.
class StopSignalScope {
public:
    StopSignalScope();
    ~StopSignalScope();
    StopSignalScope(const StopSignalScope&) = delete;
    StopSignalScope& operator=(const StopSignalScope&) = delete;

private:
    void (*m_previous_term)(int);
    void (*m_previous_int)(int);
};

/// The stop signal received since the handlers were installed (SIGTERM or SIGINT), 0 when none.
int pendingStopSignal() noexcept;

/// "SIGTERM", "SIGINT", else "signal N".
std::string stopSignalName(int signal);

/// The run stopped at a safe point because of `signal()`; what() says where and how to go on.
class StopRequested : public std::runtime_error {
public:
    StopRequested(int signal, const std::string& message)
        : std::runtime_error(message), m_signal(signal) {}
    int signal() const noexcept { return m_signal; }

private:
    int m_signal;
};

/// At a point where a run cannot write a checkpoint (inside a stage that resumes only from its
/// start or its last finished part, such as one bed's heating): throws StopRequested when a stop
/// signal is pending, saying that --resume continues from the last checkpoint. `where` names the
/// place, e.g. "heat (bed p0.1)".
void stopIfRequested(std::string_view where);

} // namespace tdem
