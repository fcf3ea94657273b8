#include "tdem/workflow/CoupledHeat.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/solver/HeatBalance.hpp"
#include "tdem/workflow/HeatStage.hpp"

#include <algorithm>

namespace tdem {

CoupledHeat::CoupledHeat(const CaseConfig& config, DemSolver& solver)
    : m_solver(solver), m_particles(solver.particles()),
      m_every(static_cast<std::uint64_t>(config.heat->every_n_steps)),
      m_heat(heatSettings(*config.heat)) {
    const Walls& walls = solver.walls();
    const auto bottom = walls.find("bottom");
    const auto plate = walls.find("plate");
    if (!bottom || !plate) {
        throw Error("coupled heat needs the cylinder container's bottom and plate");
    }
    m_bottom = *bottom;
    m_plate = *plate;
    m_conditions.assign(walls.size(), WallThermalCondition::adiabatic());
    m_conditions[m_bottom] = WallThermalCondition::fixed(config.heat->bottom_temperature);
    m_conditions[m_plate] = WallThermalCondition::fixed(config.heat->top_temperature);
    std::fill(m_particles.heat_source.begin(), m_particles.heat_source.end(),
              config.heat->particle_heat_source);
    m_stored_start = storedHeat(m_particles);
    m_books.addRow({solver.time(), m_stored_start, 0.0, 0.0, 0.0});
    if (m_heat.settings().method == HeatMethod::explicit_euler) {
        // Explicit steps run inside the contact pass: no contact list or graph per heat step.
        solver.enableConduction(ContactConduction(m_heat.settings().conductance,
                                                  solver.materials(), m_conditions, m_every));
    }
}

const HeatBalance& CoupledHeat::balance() const noexcept {
    const ContactConduction* fused = m_solver.conduction();
    return fused ? fused->balance() : m_heat.balance();
}

void CoupledHeat::afterStep() {
    if (m_solver.stepCount() % m_every != 0) {
        return;
    }
    if (!m_solver.conduction()) {
        m_solver.contacts(m_pairs, m_wall_contacts);
        m_graph.build(m_particles, m_solver.materials(), m_pairs, m_wall_contacts, m_conditions,
                      m_heat.settings().conductance);
        m_heat.step(m_particles, m_graph, static_cast<double>(m_every) * m_solver.dt());
    }
    ++m_heat_steps;
    if (m_heat_steps % 100 == 0) {
        const HeatBalance& b = balance();
        m_books.addRow({m_solver.time(), storedHeat(m_particles), b.wall_heat_flow[m_bottom],
                        b.wall_heat_flow[m_plate], b.wallHeatIn()});
    }
}

Json CoupledHeat::summary() const {
    const HeatBalance& b = balance();
    Json s = Json::object();
    s["coupled"] = true;
    s["heat_steps"] = m_heat_steps;
    s["heat_dt"] = static_cast<double>(m_every) * m_solver.dt();
    s["heat_flow_bottom"] = b.wall_heat_flow.empty() ? 0.0 : b.wall_heat_flow[m_bottom];
    s["heat_flow_top"] = b.wall_heat_flow.empty() ? 0.0 : b.wall_heat_flow[m_plate];
    s["stored_heat_change"] = storedHeat(m_particles) - m_stored_start;
    s["wall_heat_in"] = b.wallHeatIn();
    s["source_heat_in"] = b.source_heat_in;
    return s;
}

} // namespace tdem
