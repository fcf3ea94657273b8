#pragma once

// Blow-up detection: cheap checks a long run calls every ~1000 steps so that an unstable
// integration stops with a diagnosis instead of writing NaN beds (docs/reliability.md).

#include "tdem/geometry/Wall.hpp"

#include <optional>

namespace tdem {

class DemSolver;

/// Thresholds of checkHealth(). The defaults flag only states no sane run reaches.
struct HealthLimits {
    /// Largest overlap over the smaller radius of a contact (walls: the sphere's radius). Settled
    /// and compressed glass beds stay near 1e-3 (a 1 MPa bed load gives d/R ~ 2e-3), and Hertz's
    /// small-strain theory stops holding near a few percent (contact radius sqrt(R d) = 0.22 R at
    /// 0.05), so 0.05 is twenty times past real loads yet well before spheres pass through each
    /// other.
    double max_relative_overlap = 0.05;
    /// How far [m] a particle's centre may be behind a wall's surface (outside the container:
    /// past the cylinder, below the floor, above the plate) before it counts as escaped. 0: a
    /// centre behind the surface means the sphere overlaps the wall by more than its radius,
    /// twenty times the overlap bound, which only a particle shot out of the bed does.
    double escape_margin = 0.0;
    /// Mechanical energy (kinetic + elastic + gravitational) [J] of a closed system (fixed walls)
    /// at some earlier step; contacts only dissipate, so the energy may not grow past it. nullopt:
    /// no energy check (a moving plate does work on the bed).
    std::optional<double> reference_energy;
    /// Allowed growth above reference_energy, as a fraction of |reference_energy|. Velocity Verlet
    /// at dt <= 0.3 t_R keeps the energy of a Hertz impact within 1e-4 (the energy-conservation
    /// validation test), so 0.01 is a hundred times the integration error; a blow-up grows the
    /// energy by orders of magnitude.
    double energy_growth = 0.01;
};

/// What the checks measured (for progress lines and logs).
struct HealthReport {
    double max_relative_overlap = 0.0; ///< over the current contacts
    double mechanical_energy = 0.0;    ///< kinetic + elastic + gravitational [J]
    double max_speed = 0.0;            ///< fastest particle [m/s]
};

/// Checks the solver's current state against `limits`, in this order: non-finite positions,
/// velocities, angular velocities, forces or torques; particles outside `walls` (usually
/// solver.walls()); overlaps beyond the bound; energy growth. Throws tdem::Error at the first
/// failure, naming the cause, the particle (its id), the step and time, and a remedy (with dt
/// against the Rayleigh time where the time step is the likely cause). O(N) plus one pass over
/// the contacts.
HealthReport checkHealth(const DemSolver& solver, const Walls& walls, const HealthLimits& limits);

/// dt over the Rayleigh time of the smallest sphere beyond which tdem advises a smaller step.
inline constexpr double kAdvisedDtFraction = 0.3;

} // namespace tdem
