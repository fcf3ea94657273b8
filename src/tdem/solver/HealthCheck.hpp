#pragma once

// Blow-up detection: cheap checks a long run calls every ~1000 steps so that an unstable
// integration stops with a diagnosis instead of writing NaN beds (docs/reliability.md).

#include "tdem/geometry/Wall.hpp"

#include <optional>

namespace tdem {

class DemSolver;

/// Thresholds of checkHealth(). The defaults flag only states no sane run reaches.
struct HealthLimits {
    /// Largest overlap over the smaller radius of a contact (walls: the sphere's radius). The
    /// paper's highest load, 405 bar on E = 50 GPa glass, gives a mean d/R of about 0.035 (Hertz
    /// with a mean contact force ~3.5 p R^2), and the strongest force chains carry a few times the
    /// mean force (d ~ F^(2/3)): about 0.1. 0.25 leaves a factor 2.5 over that and is still far
    /// from spheres passing through each other (d = R). Lower it (e.g. 0.05) for a bed under
    /// gravity only, where d/R stays below 1e-2, to catch a blow-up earlier.
    double max_relative_overlap = 0.25;
    /// How far [m] a particle's centre may be behind a wall's surface (outside the container:
    /// past the cylinder, below the floor, above the plate) before it counts as escaped. 0: a
    /// centre behind the surface means the sphere overlaps the wall by more than its radius, four
    /// times the overlap bound, which only a particle shot out of the bed does.
    double escape_margin = 0.0;
    /// Mechanical energy (kinetic + elastic + gravitational) [J] of a closed system (fixed walls)
    /// at some earlier step; contacts only dissipate, so the energy may not grow past it. nullopt:
    /// no energy check (a moving plate does work on the bed).
    std::optional<double> reference_energy;
    /// Allowed growth above reference_energy, as a fraction of |reference_energy|. Velocity
    /// Verlet's energy error is bounded and vanishes again after each contact; mid-contact it
    /// peaks near 1% of the impact energy when a contact is resolved by only ~10 steps (a 150 m/s
    /// impact at dt = 0.2 t_R, in the tests) and near 1e-4 at bed speeds. 0.05 covers that with
    /// margin; a blow-up grows the energy by orders of magnitude.
    double energy_growth = 0.05;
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
