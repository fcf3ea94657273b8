#pragma once

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace tdem::bench {

/// What dense bed to make: the paper's (Table 1) by default.
struct BedSpec {
    std::size_t count = 7500;
    double radius = 0.002;            ///< [m]
    double container_radius = 0.0305; ///< [m]
    double youngs_modulus = 5.0e10;   ///< of the finished bed [Pa]
    std::uint64_t seed = 2019;
};

struct BedStats {
    /// Bulk solid fraction: sphere volume inside r < Rc - 2R, 2R < z < top - 2R over that volume
    /// (the paper's definition, measured by sampling points on a 0.25 R lattice).
    double solid_fraction = 0.0;
    double contacts_per_particle = 0.0; ///< 2 touching pairs / N (walls not counted)
    double wall_contacts_per_particle = 0.0;
    double height = 0.0;         ///< top of the highest sphere [m]
    double kinetic_energy = 0.0; ///< per particle, of the stored state [J]
    double seconds = 0.0;        ///< wall time it took to make
    std::uint64_t steps = 0;     ///< DEM steps to make it
};

struct Bed {
    Particles particles;
    Walls walls;
    std::vector<Material> materials; ///< one: the paper's glass at spec.youngs_modulus
    BedStats stats;
};

/// The paper's glass beads (Table 1) with Young's modulus `youngs_modulus`.
Material glass(double youngs_modulus);

/// Makes a dense bed from scratch (seconds per thousand particles): random non-overlapping
/// insertion in a column at solid fraction 0.3; settling under gravity at E = 5e6 Pa (dt from
/// the Rayleigh time, so steps are 100x longer than at 5e10) with e = 0.5, then quenched (every
/// particle moving against its net force is stopped); then stiffening by x10 per stage to the
/// target modulus, each stage with dt = 0.2 t_R of its own E and quenched. The returned bed is at
/// rest, with the paper's glass (e = 0.865, mu = 0.3) at the target modulus.
Bed makeDenseBed(const BedSpec& spec);

/// Reads the bed from `cache_path` if that file holds one made from the same spec, otherwise
/// makes it and writes it there (CSV, 17 significant digits: exact round trip).
Bed loadOrMakeDenseBed(const BedSpec& spec, const std::string& cache_path);

/// Solid fraction and contact statistics of a bed in the spec's container.
BedStats measureBed(const BedSpec& spec, const Particles& particles);

} // namespace tdem::bench
