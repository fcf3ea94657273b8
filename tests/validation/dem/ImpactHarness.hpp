#pragma once

// Two-body impacts run through the real engine (DemSolver), shared by the impact tests.

#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tdem::test {

/// What an impact looked like from outside the engine.
struct ImpactRecord {
    double contact_time = 0.0; ///< from first touch to separation [s]
    double max_overlap = 0.0;  ///< [m]
    double max_force = 0.0;    ///< largest normal force on body i [N]
    Vec3 velocity_after;       ///< of body i (sphere-sphere: relative to the centre of mass)
    Vec3 angular_velocity_after;
    double max_energy = 0.0; ///< largest kinetic + elastic energy seen during the impact [J]
};

inline Material glass(double restitution, double friction) {
    Material m;
    m.restitution = restitution;
    m.friction = friction;
    return m;
}

/// Sphere i (index 0) approaching sphere 1 along -x, or the plane z = 0 when `on_plane`.
/// The gap at the start is `gap`; the run stops one step after separation.
inline ImpactRecord runImpact(const Material& material, double radius, bool on_plane,
                              const Vec3& velocity, const Vec3& angular_velocity, double gap,
                              double dt) {
    Particles particles;
    Walls walls;
    if (on_plane) {
        particles.add({0.0, 0.0, radius + gap}, radius);
        walls.walls.push_back({"bottom", PlaneWall{{0, 0, 0}, {0, 0, 1}, {}}, 0, {}});
    } else {
        particles.add({radius + 0.5 * gap, 0.0, 0.0}, radius);
        particles.add({-radius - 0.5 * gap, 0.0, 0.0}, radius);
    }
    particles.velocity[0] = velocity;
    particles.angular_velocity[0] = angular_velocity;
    if (!on_plane) {
        particles.velocity[1] = -velocity;
        particles.angular_velocity[1] = -angular_velocity;
    }
    DemSolver solver(particles, walls, {material}, DemSettings{{0, 0, 0}, dt, 0.1 * radius});

    auto gap_now = [&] {
        return on_plane ? particles.position[0].z - radius
                        : norm(particles.position[0] - particles.position[1]) - 2.0 * radius;
    };
    ImpactRecord record;
    bool touched = false;
    double previous_gap = gap_now();
    double touch_time = 0.0;
    for (int step = 0; step < 10'000'000; ++step) {
        solver.step();
        const double g = gap_now();
        if (!touched && g < 0.0) {
            touched = true;
            // Free flight before the touch: interpolate the crossing linearly.
            touch_time = solver.time() - solver.dt() * g / (g - previous_gap);
        }
        if (touched) {
            record.max_overlap = std::max(record.max_overlap, -g);
            record.max_force = std::max(record.max_force, norm(particles.force[0]));
            record.max_energy =
                std::max(record.max_energy, particles.kineticEnergy() + solver.elasticEnergy());
            if (g >= 0.0) {
                // Near separation the force vanishes and the gap grows linearly.
                const double separation_time = solver.time() - solver.dt() * g / (g - previous_gap);
                record.contact_time = separation_time - touch_time;
                break;
            }
        }
        previous_gap = g;
    }
    record.velocity_after = particles.velocity[0];
    record.angular_velocity_after = particles.angular_velocity[0];
    return record;
}

/// The Hertz elastic impact (Johnson, Contact Mechanics, sec. 11.4): with K = 4/3 E* sqrt(R*),
/// d_max = (5 m* v^2 / (4 K))^(2/5), F_max = K d_max^(3/2), t_c = 2 I d_max / v with
/// I = int_0^1 dx / sqrt(1 - x^(5/2)), computed here by quadrature (x = 1 - u^2 removes the
/// end-point singularity), independently of the engine.
struct HertzImpact {
    double max_overlap;
    double max_force;
    double contact_time;
};

inline HertzImpact hertzImpact(double effective_modulus, double effective_radius,
                               double effective_mass, double speed) {
    const double k = 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
    const double d_max = std::pow(5.0 * effective_mass * speed * speed / (4.0 * k), 0.4);
    auto integrand = [](double u) {
        if (u == 0.0) {
            return 2.0 / std::sqrt(2.5); // limit of 2u / sqrt(1 - (1-u^2)^(5/2)) at u -> 0
        }
        return 2.0 * u / std::sqrt(1.0 - std::pow(1.0 - u * u, 2.5));
    };
    const int intervals = 20000; // Simpson: error ~1e-15 for this smooth integrand
    double sum = integrand(0.0) + integrand(1.0);
    for (int k2 = 1; k2 < intervals; ++k2) {
        sum += (k2 % 2 == 1 ? 4.0 : 2.0) * integrand(static_cast<double>(k2) / intervals);
    }
    const double integral = sum / (3.0 * intervals);
    return {d_max, k * std::pow(d_max, 1.5), 2.0 * integral * d_max / speed};
}

} // namespace tdem::test
