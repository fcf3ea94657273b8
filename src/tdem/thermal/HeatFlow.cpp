#include "tdem/thermal/HeatFlow.hpp"

#include "tdem/thermal/ParallelThreshold.hpp"

#include <algorithm>
#include <cstdint>

namespace tdem {

void computeHeatFlows(const ConductanceGraph& graph, std::span<const double> temperature,
                      std::span<const double> heat_source, std::span<double> link_flux,
                      std::span<double> heat_flow, std::span<double> wall_heat_flow) {
    const std::int64_t pair_count = static_cast<std::int64_t>(graph.pairCount());
    const std::int64_t wall_link_count = static_cast<std::int64_t>(graph.wallLinkCount());
    const std::int64_t n = static_cast<std::int64_t>(graph.particleCount());
    const auto first = graph.pairFirst();
    const auto second = graph.pairSecond();
    const auto k_pair = graph.pairConductance();
    const auto wall_particle = graph.wallLinkParticle();
    const auto k_wall = graph.wallLinkConductance();
    const auto offsets = graph.incidenceOffsets();
    const auto links = graph.incidenceLinks();
    const auto signs = graph.incidenceSigns();
    const bool has_sources = !heat_source.empty();

#pragma omp parallel if (pair_count + n >= thermal_parallel_min_items)
    {
#pragma omp for schedule(static) nowait
        for (std::int64_t c = 0; c < pair_count; ++c) {
            link_flux[c] = k_pair[c] * (temperature[second[c]] - temperature[first[c]]);
        }
#pragma omp for schedule(static)
        for (std::int64_t l = 0; l < wall_link_count; ++l) {
            link_flux[pair_count + l] =
                k_wall[l] * (graph.wallLinkTemperature(l) - temperature[wall_particle[l]]);
        }
#pragma omp for schedule(static)
        for (std::int64_t p = 0; p < n; ++p) {
            double sum = has_sources ? heat_source[p] : 0.0;
            for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) {
                sum += signs[e] * link_flux[links[e]];
            }
            heat_flow[p] = sum;
        }
    }

    std::fill(wall_heat_flow.begin(), wall_heat_flow.end(), 0.0);
    const auto wall_index = graph.wallLinkWall();
    for (std::int64_t l = 0; l < wall_link_count; ++l) {
        wall_heat_flow[wall_index[l]] += link_flux[pair_count + l];
    }
}

} // namespace tdem
