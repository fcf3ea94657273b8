#pragma once

#include "tdem/config/CaseConfig.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/workflow/Bed.hpp"
#include "tdem/workflow/BedView.hpp"
#include "tdem/workflow/Checkpointer.hpp"
#include "tdem/workflow/CoupledHeat.hpp"
#include "tdem/workflow/Progress.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tdem {

/// A bed the static heat stage works on: a compressed bed, or the bed as the DEM left it.
struct SavedBed {
    std::string label; ///< its folder under DIR/heat/ ("p16" for 16 bar; "" for the only bed)
    Particles particles;
    double plate_z; ///< the plate's height when it was saved [m]
};

/// What the stages of one run share: the case, the output folder, the bed's facts and its
/// solver, the checkpointer, and what one stage hands to a later one. Under MPI `solver` steps
/// this rank's share of the bed (DistributedDem): a stage reads the whole bed now, and writes,
/// through `view`.
struct RunContext {
    const CaseConfig& config;
    const std::filesystem::path& out;
    const BedFacts& bed;
    DemSolver& solver;
    Progress& progress;
    Checkpointer& checkpointer;
    BedView& view;
    /// [heat] coupled = true: heat advanced inside the DEM stages (the heat stage attaches it).
    std::optional<CoupledHeat> coupled;
    /// Beds saved by the compress stage for the static heat stage, in target order; under MPI
    /// each rank holds its share of each (BedView::heatShare, or its rows of the bed's file on a
    /// resume: readBedShare), never the whole bed.
    std::vector<SavedBed> saved_beds;
};

} // namespace tdem
