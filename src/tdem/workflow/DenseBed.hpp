#pragma once

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tdem {

/// What dense bed to make: the paper's (Table 1) by default.
struct DenseBedSpec {
    std::size_t count = 7500;
    double radius = 0.002;            ///< [m]
    double container_radius = 0.0305; ///< [m]
    double youngs_modulus = 5.0e10;   ///< of the finished bed [Pa]
    std::uint64_t seed = 2019;
};

struct DenseBedStats {
    /// Bulk solid fraction (analysis/BulkRegion.hpp): the bed with a 2R margin from bottom, side
    /// and top of the highest sphere.
    double solid_fraction = 0.0;
    double contacts_per_particle = 0.0; ///< 2 touching pairs / N (walls not counted)
    double wall_contacts_per_particle = 0.0;
    double height = 0.0;         ///< top of the highest sphere [m]
    double kinetic_energy = 0.0; ///< per particle, of the stored state [J]
    double seconds = 0.0;        ///< wall time it took to make
    std::uint64_t steps = 0;     ///< DEM steps to make it
};

struct DenseBed {
    Particles particles;
    Walls walls;                     ///< cylinderContainer(container_radius), no plate
    std::vector<Material> materials; ///< one: the paper's glass at spec.youngs_modulus
    DenseBedStats stats;
};

/// Receives one progress line per making stage; empty: silent.
using DenseBedLog = std::function<void(const std::string&)>;

/// The paper's glass beads (Table 1) with Young's modulus `youngs_modulus`.
Material paperGlass(double youngs_modulus);

/// Makes a dense bed from scratch (seconds per thousand particles): random non-overlapping
/// insertion (insertRandomSpheres) in a column at solid fraction 0.3; settling under gravity at
/// E = 5e6 Pa (dt from the Rayleigh time, so steps are 100x longer than at 5e10) with e = 0.5,
/// then kinetic-energy quenching; then stiffening by x10 per stage to the target modulus, each
/// stage with dt = 0.2 t_R of its own E and quenched. The returned bed is at rest, with the
/// paper's glass (e = 0.865, mu = 0.3) at the target modulus. The result is the same on any
/// OpenMP thread count.
DenseBed makeDenseBed(const DenseBedSpec& spec, const DenseBedLog& log = {});

/// Reads the bed from `cache_path` if that file holds one made from the same spec, otherwise
/// makes it and writes it there (particle CSV, 17 significant digits: exact round trip, with the
/// spec and the making cost on '#' lines the CSV reader skips).
DenseBed loadOrMakeDenseBed(const DenseBedSpec& spec, const std::filesystem::path& cache_path,
                            const DenseBedLog& log = {});

/// Solid fraction and contact statistics of a bed in the spec's container.
DenseBedStats measureDenseBed(const DenseBedSpec& spec, const Particles& particles);

} // namespace tdem
