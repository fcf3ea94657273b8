#include "tdem/workflow/CaseConfig.hpp"

namespace tdem {

double mechanicalTimeStep(const SimulationConfig& simulation, const Material& material,
                          double min_radius) noexcept {
    return simulation.dt ? *simulation.dt
                         : simulation.dt_fraction * rayleighTime(material, min_radius);
}

double neighborSkin(const SimulationConfig& simulation, double max_radius) noexcept {
    return simulation.neighbor_skin ? *simulation.neighbor_skin : 0.02 * max_radius;
}

} // namespace tdem
