#pragma once

// The radii and materials of a randomly inserted bed, drawn from the case's size distribution and
// material mixture (docs/models.md, "Insertion"). Drawn serially from the seed: the same bed for
// any thread count.

#include "tdem/config/CaseConfig.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tdem {

/// One radius and one sphere-material index per sphere to insert, largest sphere first.
struct BedComposition {
    std::vector<double> radii;            ///< [m], descending
    std::vector<std::uint16_t> materials; ///< indices into sphereMaterials()
};

/// Draws particles.count radii and materials. Discrete sizes and the material mixture are split
/// into whole counts by the largest remainder (the shares are met to one sphere); normal and
/// log-normal radii are drawn and drawn again outside the bounds. Materials are dealt to the
/// spheres in a seeded random order, independent of their size. `material_names` are the names of
/// sphereMaterials() (sphereMaterialNames()), to which the mixture's names are matched.
/// "mono" of [material] gives particles.radius and material 0 for all, drawing nothing.
BedComposition drawBedComposition(const ParticlesConfig& particles,
                                  std::span<const std::string> material_names);

} // namespace tdem
