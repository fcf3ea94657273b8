#include "tdem/solver/HeatStability.hpp"

#include "tdem/thermal/ParallelThreshold.hpp"

#include <algorithm>
#include <cstdint>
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

} // namespace tdem
