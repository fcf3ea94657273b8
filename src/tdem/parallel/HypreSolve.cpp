#include "tdem/parallel/HypreSolve.hpp"

#include "tdem/core/Error.hpp"

#include <fmt/format.h>
#include <numeric>

#ifdef TDEM_MPI
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
#endif

namespace tdem {

void DistributedRows::addRow(std::span<const int> row_columns, std::span<const double> row_values) {
    columns.insert(columns.end(), row_columns.begin(), row_columns.end());
    values.insert(values.end(), row_values.begin(), row_values.end());
    offsets.push_back(static_cast<int>(columns.size()));
}

#ifdef TDEM_MPI

namespace {

/// Enough for the beds of the static heat stage (BoomerAMG-PCG takes tens of iterations); a
/// solve that needs more is reported, not returned.
constexpr int kHypreMaxIterations = 1000;

void initialiseHypre() {
    static const bool initialised = [] {
        HYPRE_Init();
        return true;
    }();
    (void)initialised;
}

} // namespace

struct HyprePcg::State {
    int first = 0;
    int count = 0;
    double tolerance = 0.0;
    std::vector<int> indices; ///< first .. first + count - 1
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_IJVector b = nullptr;
    HYPRE_IJVector x = nullptr;
    HYPRE_Solver pcg = nullptr;
    HYPRE_Solver amg = nullptr;
    bool set_up = false;

    HYPRE_IJVector makeVector() const {
        HYPRE_IJVector v = nullptr;
        HYPRE_IJVectorCreate(MPI_COMM_WORLD, first, first + count - 1, &v);
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(v);
        return v;
    }

    ~State() {
        if (amg) {
            HYPRE_BoomerAMGDestroy(amg);
        }
        if (pcg) {
            HYPRE_ParCSRPCGDestroy(pcg);
        }
        for (HYPRE_IJVector v : {b, x}) {
            if (v) {
                HYPRE_IJVectorDestroy(v);
            }
        }
        if (matrix) {
            HYPRE_IJMatrixDestroy(matrix);
        }
    }
};

HyprePcg::HyprePcg(const DistributedRows& rows, double tolerance)
    : m_state(std::make_unique<State>()) {
    initialiseHypre();
    State& s = *m_state;
    s.first = rows.first;
    s.count = rows.count();
    s.tolerance = tolerance;
    s.indices.resize(static_cast<std::size_t>(s.count));
    std::iota(s.indices.begin(), s.indices.end(), s.first);
    const int last = s.first + s.count - 1;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, s.first, last, s.first, last, &s.matrix);
    HYPRE_IJMatrixSetObjectType(s.matrix, HYPRE_PARCSR);
    std::vector<int> sizes(static_cast<std::size_t>(s.count));
    for (int r = 0; r < s.count; ++r) {
        sizes[static_cast<std::size_t>(r)] = rows.offsets[r + 1] - rows.offsets[r];
    }
    HYPRE_IJMatrixSetRowSizes(s.matrix, sizes.data());
    HYPRE_IJMatrixInitialize(s.matrix);
    if (s.count > 0) {
        HYPRE_IJMatrixSetValues(s.matrix, s.count, sizes.data(), s.indices.data(),
                                rows.columns.data(), rows.values.data());
    }
    HYPRE_IJMatrixAssemble(s.matrix);
    s.b = s.makeVector();
    s.x = s.makeVector();

    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &s.pcg);
    HYPRE_PCGSetTol(s.pcg, tolerance);
    HYPRE_PCGSetAbsoluteTol(s.pcg, 0.0);
    HYPRE_PCGSetMaxIter(s.pcg, kHypreMaxIterations);
    HYPRE_PCGSetTwoNorm(s.pcg, 1);
    HYPRE_PCGSetPrintLevel(s.pcg, 0);
    HYPRE_BoomerAMGCreate(&s.amg);
    HYPRE_BoomerAMGSetPrintLevel(s.amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(s.amg, 8); // PMIS: parallel, the same on any rank count's rows
    HYPRE_BoomerAMGSetRelaxType(s.amg, 6);   // symmetric hybrid Gauss-Seidel: an SPD V-cycle
    HYPRE_BoomerAMGSetNumSweeps(s.amg, 1);
    HYPRE_BoomerAMGSetTol(s.amg, 0.0);
    HYPRE_BoomerAMGSetMaxIter(s.amg, 1);
    HYPRE_PCGSetPrecond(s.pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), s.amg);
}

HyprePcg::~HyprePcg() = default;

KrylovReport HyprePcg::solve(std::span<const double> b, std::span<double> x) {
    State& s = *m_state;
    if (b.size() != static_cast<std::size_t>(s.count) || x.size() != b.size()) {
        throw Error(fmt::format("HyprePcg::solve: {} rows here but b has {} and x {} entries",
                                s.count, b.size(), x.size()));
    }
    if (s.count > 0) {
        HYPRE_IJVectorSetValues(s.b, s.count, s.indices.data(), b.data());
        HYPRE_IJVectorSetValues(s.x, s.count, s.indices.data(), x.data());
    }
    HYPRE_IJVectorAssemble(s.b);
    HYPRE_IJVectorAssemble(s.x);
    HYPRE_ParCSRMatrix a = nullptr;
    HYPRE_ParVector pb = nullptr;
    HYPRE_ParVector px = nullptr;
    HYPRE_IJMatrixGetObject(s.matrix, reinterpret_cast<void**>(&a));
    HYPRE_IJVectorGetObject(s.b, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(s.x, reinterpret_cast<void**>(&px));
    if (!s.set_up) {
        HYPRE_ParCSRPCGSetup(s.pcg, a, pb, px);
        s.set_up = true;
    }
    HYPRE_ParCSRPCGSolve(s.pcg, a, pb, px);
    KrylovReport report;
    HYPRE_PCGGetNumIterations(s.pcg, &report.iterations);
    HYPRE_PCGGetFinalRelativeResidualNorm(s.pcg, &report.relative_residual);
    int converged = 0;
    HYPRE_PCGGetConverged(s.pcg, &converged);
    HYPRE_ClearAllErrors();
    if (s.count > 0) {
        HYPRE_IJVectorGetValues(s.x, s.count, s.indices.data(), x.data());
    }
    if (converged == 0) {
        throw Error(fmt::format("the distributed heat solve (hypre BoomerAMG-PCG) stopped after "
                                "{} iterations at a relative residual of {:.3g}, above {:.3g}; "
                                "is a conductance or heat capacity not finite?",
                                report.iterations, report.relative_residual, s.tolerance));
    }
    return report;
}

#else

struct HyprePcg::State {};

HyprePcg::HyprePcg(const DistributedRows&, double) {
    throw Error("the distributed heat solver needs an MPI build (configure with TDEM_MPI=ON and "
                "hypre installed: scripts/install-deps)");
}

HyprePcg::~HyprePcg() = default;

KrylovReport HyprePcg::solve(std::span<const double>, std::span<double>) {
    return {};
}

#endif

} // namespace tdem
