// A hot random bed in vacuum: the radiative share of its effective conductivity (with radiation
// less without) against the Breitbach-Barthels radiative term at the bed's porosity, at 600 K and
// 1000 K (docs/validation.md, "Radiation", states the band and why).

#include "ThermalBeds.hpp"
#include "tdem/analysis/BulkRegion.hpp"
#include "tdem/solver/HeatSteady.hpp"
#include "tdem/workflow/DenseBed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

namespace tdem {
namespace {

constexpr double kRadiativeEmissivity = 0.8;
constexpr double kRadiativeSolid = 30.0; // [W/(m K)], graphite-like pebbles

/// Breitbach & Barthels (1980), the radiative conductivity of a pebble bed [W/(m K)] (in the form
/// of the KTA 3102.2 rule): porosity `eps`, emissivity `e`, solid conductivity `ks`, sphere
/// diameter `d`, temperature `t`.
double breitbachBarthels(double eps, double e, double ks, double d, double t) {
    const double four_sigma_t3_d = 4.0 * 5.670374419e-8 * t * t * t * d;
    const double lambda_s = ks / four_sigma_t3_d;
    const double b = 1.25 * std::pow((1.0 - eps) / eps, 10.0 / 9.0);
    const double f = 2.0 / e - 1.0;
    return four_sigma_t3_d *
           ((1.0 - std::sqrt(1.0 - eps)) * eps +
            std::sqrt(1.0 - eps) / f * (b + 1.0) / b / (1.0 + 1.0 / (f * lambda_s)));
}

/// A settled bed of 4 mm spheres in a cylinder 16 radii wide (made once for this file).
const DenseBed& radiativeBed() {
    static const DenseBed bed = [] {
        DenseBedSpec spec;
        spec.count = 700;
        spec.container_radius = 8.0 * spec.radius;
        return makeDenseBed(spec);
    }();
    return bed;
}

struct RadiativeBulk {
    double conductivity = 0.0;   ///< [W/(m K)] of its core (test::coreConductivity)
    double solid_fraction = 0.0; ///< of its core
};

/// The bed between an isothermal floor and a plate on its top, `t` +- 5 K, with or without
/// radiation: the conductivity of its core, 2R from the side wall and 4R from floor and plate.
RadiativeBulk radiativeBulk(double t, bool radiate) {
    const DenseBed& made = radiativeBed();
    test::Bed bed;
    bed.particles = made.particles;
    bed.materials = {test::material(kRadiativeSolid, 700.0)};
    bed.materials[0].youngs_modulus = made.materials[0].youngs_modulus;
    bed.materials[0].emissivity = kRadiativeEmissivity;
    const double top = test::topOf(bed.particles);
    const double radius = bed.particles.radius[0];
    const double container = 8.0 * radius;
    bed.walls = cylinderContainer(container, top);
    bed.conditions = {WallThermalCondition::fixed(t + 5.0), WallThermalCondition::adiabatic(),
                      WallThermalCondition::fixed(t - 5.0)};
    ConductanceSettings settings;
    if (radiate) {
        RadiationExchange radiation;
        radiation.temperature = t;
        radiation.wall_emissivity = kRadiativeEmissivity;
        settings.radiation = radiation;
    }
    bed.build(settings);
    // Clusters that touch no wall (in vacuum) keep their mean temperature: t, off the fit.
    std::fill(bed.particles.temperature.begin(), bed.particles.temperature.end(), t);
    solveSteadyState(bed.particles, bed.graph);
    RadiativeBulk result;
    result.conductivity =
        test::coreConductivity(bed, container - 2.0 * radius, 4.0 * radius, top - 4.0 * radius);
    const BulkRegion region{2.0 * radius, top - 2.0 * radius, 0.0, 0.0, container, 2.0 * radius};
    result.solid_fraction = bulkSolidFraction(bed.particles, region);
    return result;
}

TEST(RadiativeBed, RadiativeShareAgainstBreitbachBarthels) {
    double ratios[2] = {0.0, 0.0};
    double shares[2] = {0.0, 0.0};
    int k = 0;
    for (const double t : {600.0, 1000.0}) {
        const RadiativeBulk vacuum = radiativeBulk(t, false);
        const RadiativeBulk hot = radiativeBulk(t, true);
        const double share = hot.conductivity - vacuum.conductivity;
        const double eps = 1.0 - hot.solid_fraction;
        const double d = 2.0 * radiativeBed().particles.radius[0];
        const double expected = breitbachBarthels(eps, kRadiativeEmissivity, kRadiativeSolid, d, t);
        std::printf("RadiativeBed: T = %.0f K, porosity %.4f: kappa %.5g (contacts %.5g), "
                    "radiative %.5g W/m/K, Breitbach-Barthels %.5g, ratio %.4f\n",
                    t, eps, hot.conductivity, vacuum.conductivity, share, expected,
                    share / expected);
        ratios[k] = share / expected;
        shares[k] = share;
        ++k;
    }
    // The band of docs/validation.md: 0.40-0.85 of Breitbach-Barthels (measured 0.74 at 600 K,
    // 0.48 at 1000 K). The pairs reach the first shell only (no radiation across the pores to
    // farther spheres, which the correlation's (1 - sqrt(1 - eps)) eps term carries) and the
    // point-source view factor is smallest near contact, so the model falls below; the share
    // grows with T less than T^3 because radiation and contacts share paths (the contacts'
    // network alone does not carry the bed).
    for (const double ratio : ratios) {
        EXPECT_GT(ratio, 0.40);
        EXPECT_LT(ratio, 0.85);
    }
    const double growth = shares[1] / shares[0];
    EXPECT_GT(growth, 2.0);
    EXPECT_LT(growth, std::pow(1000.0 / 600.0, 3.0));
}

} // namespace
} // namespace tdem
