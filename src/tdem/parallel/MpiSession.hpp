#pragma once

namespace tdem {

/// MPI's lifetime in a program: MPI_Init_thread (funneled: OpenMP threads inside a rank, MPI
/// calls from the master thread only) on construction, MPI_Finalize on destruction. In a serial
/// build, or when `only_under_mpirun` and the process was not started by mpirun, nothing: a
/// plain `tdem run` stays a plain process (MPI's singleton start-up is slow and, as root, refused).
class MpiSession {
public:
    MpiSession(int& argc, char**& argv, bool only_under_mpirun);
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    ~MpiSession();

    /// True when mpirun (Open MPI, MPICH or a PMI launcher) started this process.
    static bool launchedByMpirun() noexcept;
    /// Ends every rank at once (MPI_Abort) with `code`, after a rank printed why; exit(code) in
    /// a serial run.
    [[noreturn]] static void abortAll(int code);
    /// After this rank caught an error: whether every rank reaches this call within `timeout_s`
    /// (a barrier on a communicator of its own, so it cannot match a collective of the run).
    /// True: the error was found by every rank alike (input read by each, a decision taken on
    /// values every rank shares), so one rank may print it and all exit; false: this rank alone
    /// failed, and the others wait in a collective that will never end (abortAll()). True in a
    /// serial run.
    static bool everyRankFailed(double timeout_s);

private:
    bool m_started = false;
};

} // namespace tdem
