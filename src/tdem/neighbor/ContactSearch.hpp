#pragma once

#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/core/Particles.hpp"
#include "tdem/geometry/Wall.hpp"

namespace tdem {

/// All touching pairs and particle-wall contacts of a static configuration, found with a cell
/// grid, in the deterministic order PairContacts/WallContacts document. For a bed that moves, the
/// DEM's Verlet list is cheaper; this is for saved and imported beds.
void findContacts(const Particles& particles, const Walls& walls, PairContacts& pairs,
                  WallContacts& wall_contacts);

} // namespace tdem
