#include "tdem/parallel/MpiSession.hpp"

#include "tdem/core/Error.hpp"

#include <chrono>
#include <cstdlib>
#include <thread>

#ifdef TDEM_MPI
#include <mpi.h>
#endif

namespace tdem {

#ifdef TDEM_MPI
namespace {
/// The barrier of everyRankFailed(): MPI_COMM_WORLD's duplicate, made at MPI_Init.
MPI_Comm g_failure_comm = MPI_COMM_NULL;
} // namespace
#endif

bool MpiSession::launchedByMpirun() noexcept {
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
        if (std::getenv(variable) != nullptr) {
            return true;
        }
    }
    return false;
}

MpiSession::MpiSession(int& argc, char**& argv, bool only_under_mpirun) {
#ifdef TDEM_MPI
    if (only_under_mpirun && !launchedByMpirun()) {
        return;
    }
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw Error("MPI: MPI_Init_thread failed");
    }
    m_started = true;
    MPI_Comm_dup(MPI_COMM_WORLD, &g_failure_comm);
#else
    (void)argc;
    (void)argv;
    (void)only_under_mpirun;
#endif
}

MpiSession::~MpiSession() {
#ifdef TDEM_MPI
    if (m_started) {
        MPI_Comm_free(&g_failure_comm);
        MPI_Finalize();
    }
#endif
}

void MpiSession::abortAll(int code) {
#ifdef TDEM_MPI
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised != 0) {
        MPI_Abort(MPI_COMM_WORLD, code);
    }
#endif
    std::exit(code);
}

bool MpiSession::everyRankFailed(double timeout_s) {
#ifdef TDEM_MPI
    if (g_failure_comm == MPI_COMM_NULL) {
        return true;
    }
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Ibarrier(g_failure_comm, &request);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done != 0) {
            return true;
        }
        if (std::chrono::steady_clock::now() > until) {
            return false; // the request is left: abortAll() follows
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
#else
    (void)timeout_s;
    return true;
#endif
}

} // namespace tdem
