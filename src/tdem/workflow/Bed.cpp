#include "tdem/workflow/Bed.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/workflow/BedComposition.hpp"
#include "tdem/workflow/Insertion.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <utility>

namespace tdem {

BedFacts factsOf(const Bed& bed) {
    const std::vector<double>& radius = bed.particles.radius;
    return {bed.particles.localCount(),
            radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end()),
            rayleighTime(bed.particles, bed.materials)};
}

Bed makeBed(const CaseConfig& config) {
    Bed bed;
    // The spheres' materials first ([material], then [materials.<name>]), then container wall w
    // of kContainerWalls, each its own so a case can give one wall another friction. Walls of
    // equal materials mix to the same constants, bit for bit, as when all shared one.
    bed.materials = caseMaterials(config);
    const std::vector<std::string> names = sphereMaterialNames(config);
    const ContainerConfig& container = config.container;
    if (config.particles.file) {
        ParticleFileContents contents =
            readParticleFile(*config.particles.file, names, typeMaterials(config));
        bed.particles = std::move(contents.particles);
        // A file without temperatures starts at [heat]'s, as an inserted bed does (coupled heat
        // runs from these; the static stage sets its own).
        if (!contents.has_temperature && config.heat) {
            std::fill(bed.particles.temperature.begin(), bed.particles.temperature.end(),
                      config.heat->initial_temperature);
        }
    } else {
        const ParticlesConfig& p = config.particles;
        const double height = insertionHeight(p, container.radius);
        const BedComposition composition = drawBedComposition(p, names);
        insertRandomSpheres(bed.particles, composition.radii, composition.materials,
                            {container.radius, 0.0, height}, p.seed,
                            config.heat ? config.heat->initial_temperature : 0.0);
    }
    if (container.type == ContainerType::Cylinder) {
        bed.walls =
            cylinderContainer(container.radius, container.plate_z.value_or(container.height),
                              wallMaterialIndex(config, 0));
        for (std::size_t w = 0; w < kContainerWalls.size(); ++w) {
            if (const auto index = bed.walls.find(kContainerWalls[w])) {
                bed.walls.walls[*index].material = wallMaterialIndex(config, w);
            }
        }
    }
    return bed;
}

DemSettings solverSettings(const CaseConfig& config, const Bed& bed, int ranks) {
    const auto max_r = std::max_element(bed.particles.radius.begin(), bed.particles.radius.end());
    DemSettings settings;
    settings.gravity = config.simulation.gravity;
    // The smallest Rayleigh time of the bed's spheres, each of its own material: for one material
    // that of the smallest sphere, as mechanicalTimeStep() gives it.
    settings.dt = config.simulation.dt
                      ? *config.simulation.dt
                      : config.simulation.dt_fraction * rayleighTime(bed.particles, bed.materials);
    settings.skin = neighborSkin(config.simulation, *max_r);
    // A chosen skin is kept; the default grows up to a radius while spheres fall fast.
    settings.max_skin = config.simulation.neighbor_skin ? settings.skin : *max_r;
    settings.sum_order = sumOrderFor(config.simulation.sum_order, ranks);
    return settings;
}

DemSolver makeSolver(const CaseConfig& config, Bed& bed, int ranks) {
    return DemSolver(bed.particles, bed.walls, bed.materials, solverSettings(config, bed, ranks));
}

std::uint64_t stepsFor(double duration, double dt, const CaseConfig& config, std::string_view key) {
    constexpr double kMostSteps = 1e11; // weeks even for a small bed
    const double steps = duration / dt;
    if (!(steps <= kMostSteps)) {
        throw Error({config.source.string(), 0, std::string(key)},
                    fmt::format("{:.4g} s is {:.3g} mechanical steps of dt = {:.3g} s, more than "
                                "any run can take ({:.0e}); dt comes from the smallest radius "
                                "and the material: check the radii (particles.radius or the "
                                "bed file) and material.youngs_modulus",
                                duration, steps, dt, kMostSteps));
    }
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(steps)));
}

double plateHeight(const Walls& walls) {
    const auto plate = walls.find("plate");
    return plate ? std::get<PlaneWall>(walls.walls[*plate].shape).point.z : 0.0;
}

} // namespace tdem
