#include "tdem/solver/HeatStability.hpp"

#include "tdem/thermal/ParallelThreshold.hpp"

#include <algorithm>
#include <cstdint>
#include <fmt/format.h>
#include <limits>

namespace tdem {

double explicitStableTimeStep(const ConductanceGraph& graph, const Particles& particles) {
    const auto total = graph.totalConductance();
    const std::int64_t n = static_cast<std::int64_t>(graph.particleCount());
    double bound = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min                                            \
                                                    : bound) if (n >= thermal_parallel_min_items)
    for (std::int64_t p = 0; p < n; ++p) {
        if (total[p] > 0.0) {
            bound =
                std::min(bound, particles.heatCapacityOf(static_cast<std::size_t>(p)) / total[p]);
        }
    }
    return bound;
}

std::string unstableExplicitStepMessage(double dt, double bound) {
    return fmt::format(
        "explicit heat time step dt = {:.6g} s exceeds the stability bound min_i C_i / sum_j k_ij "
        "= {:.6g} s; use dt <= {:.6g} s or an implicit solver",
        dt, bound, bound);
}

} // namespace tdem
