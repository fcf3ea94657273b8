#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace tdem {

/// This rank's rows of a distributed sparse symmetric positive definite matrix: rows [first,
/// first + count) of the global numbering (the ranks' blocks follow each other in rank order),
/// in CSR form with global column numbers.
struct DistributedRows {
    int first = 0;
    std::vector<int> offsets{0}; ///< count() + 1 entries
    std::vector<int> columns;
    std::vector<double> values;

    int count() const noexcept { return static_cast<int>(offsets.size()) - 1; }
    /// Appends a row (its entries: global columns and values).
    void addRow(std::span<const int> row_columns, std::span<const double> row_values);
};

/// How a solve ended.
struct KrylovReport {
    int iterations = 0;
    double relative_residual = 0.0; ///< ||b - A x|| / ||b|| (two-norm)
};

/// The relative residual the distributed solves stop at, ||b - A x|| / ||b|| <= 1e-14: a few
/// hundred times double's epsilon, as tight as conjugate gradients converge reliably before
/// round-off stalls them. The error left in the temperatures is then about the condition number
/// times 1e-14 relative (docs/reliability.md, "Heat under MPI"), which keeps kappa_eff within
/// 1e-10 of the serial direct solve on the beds tested.
inline constexpr double kHypreRelativeTolerance = 1e-14;

/// Conjugate gradients preconditioned by BoomerAMG (hypre's algebraic multigrid, one V-cycle
/// per iteration, symmetric smoothing so the preconditioner is SPD) over one distributed matrix,
/// set up once and used for any number of right-hand sides. Collective: every rank constructs it
/// and calls solve() together. Needs an MPI build (TDEM_MPI); elsewhere construction throws.
class HyprePcg {
public:
    HyprePcg(const DistributedRows& rows, double tolerance = kHypreRelativeTolerance);
    ~HyprePcg();
    HyprePcg(const HyprePcg&) = delete;
    HyprePcg& operator=(const HyprePcg&) = delete;

    /// Solves A x = b for this rank's rows; `x` holds the first guess on entry. Throws a
    /// tdem::Error (on every rank) when the tolerance is not reached.
    KrylovReport solve(std::span<const double> b, std::span<double> x);

private:
    struct State;
    std::unique_ptr<State> m_state;
};

} // namespace tdem
