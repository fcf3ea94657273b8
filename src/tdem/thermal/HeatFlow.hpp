#pragma once

#include "tdem/thermal/ConductanceGraph.hpp"

#include <span>

namespace tdem {

/// One conduction pass at the temperatures `temperature` [K]:
///   link_flux[l]      heat flow through link l into its first particle [W] (size linkCount()),
///   heat_flow[p]      net heat flow into particle p: its links plus heat_source[p] [W],
///   wall_heat_flow[w] heat flow from wall w into the bed [W] (size wallCount()).
/// `heat_source` may be empty (no sources). The gather runs over the CSR incidence in a fixed
/// order, so every value is bitwise the same for any OpenMP thread count.
void computeHeatFlows(const ConductanceGraph& graph, std::span<const double> temperature,
                      std::span<const double> heat_source, std::span<double> link_flux,
                      std::span<double> heat_flow, std::span<double> wall_heat_flow);

} // namespace tdem
