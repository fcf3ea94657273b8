#pragma once
// Small beds for the thermal validation tests, and the conductance laws' references
// (LawReferences.hpp) looked up by name.

#include "LawReferences.hpp"
#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/core/Material.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/thermal/ConductanceGraph.hpp"
#include "tdem/thermal/ConductanceLaw.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <variant>
#include <vector>

namespace tdem::test {

/// Half-resistance r(kappa, a) [K/W] of the law called `law` with its default parameters, from
/// LawReferences.hpp (not from the law headers).
inline double referenceHalfResistance(const std::string& law, double kappa, double a) {
    return std::visit(
        [&]<class Law>(const Law& l) {
            return TwoSphereReference<Law>::halfResistance(l, kappa, a);
        },
        parseConductanceLaw(law));
}

/// The names of every law in the registry.
inline const std::vector<std::string>& allLawNames() {
    static const std::vector<std::string> names(conductance_law_names.begin(),
                                                conductance_law_names.end());
    return names;
}

/// A configuration with its contacts and a network built on it.
struct Bed {
    Particles particles;
    std::vector<Material> materials;
    Walls walls;
    std::vector<WallThermalCondition> conditions;
    PairContacts pairs;
    WallContacts wall_contacts;
    ConductanceGraph graph;

    void build(const ConductanceSettings& settings = {}) {
        particles.setDerived(materials);
        // With a gas or radiation the links reach past contact (pairs apart conduct through them).
        findContacts(particles, walls, pairs, wall_contacts, linkReach(settings));
        graph.build(particles, materials, pairs, wall_contacts, conditions, settings);
    }
};

inline PlaneWall plane(double z, double normal_z) {
    return PlaneWall{{0.0, 0.0, z}, {0.0, 0.0, normal_z}, {}};
}

/// A glass-like material with the given conductivity and specific heat.
inline Material material(double conductivity, double heat_capacity, double density = 2500.0) {
    Material m;
    m.conductivity = conductivity;
    m.heat_capacity = heat_capacity;
    m.density = density;
    return m;
}

/// A jittered simple cubic bed (nx * ny * nz, spacing slightly below 2R so most neighbours touch)
/// resting on a bottom plane at z = 0 under a plate just below the top layer's tops, inside a
/// cylinder that touches the outer columns. Radii, overlaps and temperatures are random (seeded).
/// Walls: bottom (isothermal 500 K), side (adiabatic), plate (isothermal 300 K).
inline Bed randomBed(int nx, int ny, int nz, unsigned seed) {
    Bed bed;
    bed.materials = {material(205.0, 900.0), material(50.0, 500.0, 7800.0)};
    // Used only where a test turns radiation on (ConductanceSettings::radiation).
    bed.materials[0].emissivity = 0.8;
    bed.materials[1].emissivity = 0.3;
    const double radius = 0.002;
    const double spacing = 2.0 * radius * 0.998;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(-2e-6, 2e-6);
    std::uniform_real_distribution<double> radius_scale(0.9990, 1.0010);
    std::uniform_real_distribution<double> temperature(300.0, 500.0);
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                const double r = radius * radius_scale(rng);
                const double cx = (i - 0.5 * (nx - 1)) * spacing + jitter(rng);
                const double cy = (j - 0.5 * (ny - 1)) * spacing + jitter(rng);
                const double cz = r - 1e-6 + k * spacing + jitter(rng);
                const auto mat = static_cast<std::uint16_t>((i + j + k) % 3 == 0 ? 1 : 0);
                bed.particles.add({cx, cy, cz}, r, mat, temperature(rng));
            }
        }
    }
    // The cylinder reaches just into the corner columns.
    const double half_x = 0.5 * (nx - 1) * spacing;
    const double half_y = 0.5 * (ny - 1) * spacing;
    const double cylinder = std::sqrt(half_x * half_x + half_y * half_y) + radius - 1e-6;
    // The plate sits as far into the nominal top layer as the bottom does into the first one.
    bed.walls = cylinderContainer(cylinder, (nz - 1) * spacing + 2.0 * radius - 2e-6);
    bed.conditions = {WallThermalCondition::fixed(500.0), WallThermalCondition::adiabatic(),
                      WallThermalCondition::fixed(300.0)};
    return bed;
}

/// The height of the highest sphere's top [m] (where a plate resting on the bed sits).
inline double topOf(const Particles& particles) {
    double top = 0.0;
    for (std::size_t p = 0; p < particles.size(); ++p) {
        top = std::max(top, particles.position[p].z + particles.radius[p]);
    }
    return top;
}

/// The conductivity [W/(m K)] of a solved bed's core (centres within `core` of the axis, between
/// heights `low` and `high`): the heat flow up through the mid plane over the links that cross
/// it inside the core, over the core's area and the least-squares slope of T(z) of its spheres.
inline double coreConductivity(const Bed& bed, double core, double low, double high) {
    const double mid = 0.5 * (low + high);
    const auto in_core = [&](const Vec3& x) { return std::hypot(x.x, x.y) < core; };
    double flow = 0.0;
    const auto first = bed.graph.pairFirst();
    const auto second = bed.graph.pairSecond();
    const auto k = bed.graph.pairConductance();
    const Particles& p = bed.particles;
    for (std::size_t l = 0; l < first.size(); ++l) {
        const Vec3& xi = p.position[first[l]];
        const Vec3& xj = p.position[second[l]];
        if ((xi.z < mid) != (xj.z < mid) && in_core(0.5 * (xi + xj))) {
            const double up = k[l] * (p.temperature[first[l]] - p.temperature[second[l]]);
            flow += xi.z < mid ? up : -up;
        }
    }
    double n = 0.0, sz = 0.0, st = 0.0, szz = 0.0, szt = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        if (in_core(x) && x.z > low && x.z < high) {
            n += 1.0;
            sz += x.z;
            st += p.temperature[i];
            szz += x.z * x.z;
            szt += x.z * p.temperature[i];
        }
    }
    const double slope = (n * szt - sz * st) / (n * szz - sz * sz);
    return -flow / (std::numbers::pi * core * core * slope);
}

} // namespace tdem::test
