#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/solver/HeatSettings.hpp"
#include "tdem/thermal/Radiation.hpp"
#include "tdem/workflow/Progress.hpp"

#include <filesystem>
#include <optional>

namespace tdem {

/// The solver choices of a [heat] section (law with its parameter, contact radius, method).
HeatSettings heatSettings(const HeatConfig& heat);

/// Radiation (thermal/Radiation.hpp) when a sphere material or the walls' has an emissivity > 0:
/// linearised about the mean of the bottom's and plate's temperatures (the static stage and the
/// implicit coupled networks; the explicit contact pass takes the exact exchange), the walls with
/// the wall material's emissivity; nothing otherwise.
std::optional<RadiationExchange> caseRadiation(const CaseConfig& config);

/// Heats one static bed (docs/models.md, "heat" under "Stages", and "Analysis"): bottom wall and
/// plate isothermal, side adiabatic, particles at the initial temperature. Solves the steady
/// network first (kappa_eff, T_steady), then, unless the solver is "steady", integrates in time and
/// records the binned profile at the profile times, the mid-height probe and the heat books. Fits
/// gamma and tau. Writes into `dir`: state.csv (final temperatures), profile.csv, probe.csv,
/// heat.csv, summary.json, and with output.vtk its ParaView frames (frames.pvd: HeatFrames.hpp);
/// returns the summary. `bed`: the whole bed on one rank; under MPI this rank's share of it (any
/// split, each particle on one rank: SavedBed), the ranks' network built from the shares
/// (DistributedHeat), rank 0 writing. Collective.
Json heatBed(const CaseConfig& config, Particles bed, double plate_z,
             const std::filesystem::path& dir, Progress& progress);

} // namespace tdem
