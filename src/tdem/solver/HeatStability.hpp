#pragma once

#include "tdem/thermal/ConductanceGraph.hpp"

#include <string>

namespace tdem {

/// The explicit (forward Euler) time-step bound dt_max = min_i C_i / sum_j k_ij [s], the sum over
/// the pair and isothermal-wall conductances of particle i (docs/models.md, "Explicit stability
/// bound"). Below it every new temperature is a convex combination of old ones (no overshoot,
/// maximum principle); forward Euler stays stable, though oscillating, up to twice it (Gershgorin).
/// Particles without conductances impose nothing: the result is +infinity for a network without
/// links.
double explicitStableTimeStep(const ConductanceGraph& graph, const Particles& particles);

/// What a run is told when its explicit step `dt` exceeds `bound` (explicitStableTimeStep).
std::string unstableExplicitStepMessage(double dt, double bound);

} // namespace tdem
