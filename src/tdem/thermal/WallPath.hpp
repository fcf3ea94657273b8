#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace tdem {

/// Whether heat can flow from one wall to another through the contact network, with the counts a
/// user needs to see why not.
struct WallPath {
    std::size_t touching_first = 0;  ///< spheres in contact with the first wall
    std::size_t touching_second = 0; ///< spheres in contact with the second wall
    /// Spheres in a connected part of the contact graph that touches both walls: 0 means no
    /// conducting path, so the steady heat flow between the walls is 0 (kappa_eff = 0).
    std::size_t connected = 0;

    bool exists() const noexcept { return connected > 0; }
};

/// The path between walls `first_wall` and `second_wall` of the network whose pair links join
/// `pair_first[l]` and `pair_second[l]` and whose wall links join sphere `wall_particle[l]` to
/// wall `wall_index[l]` (ConductanceGraph's arrays), for `particle_count` spheres. Pure: union-find
/// over the pairs, then one pass over the wall links.
WallPath wallPath(std::size_t particle_count, std::span<const std::uint32_t> pair_first,
                  std::span<const std::uint32_t> pair_second,
                  std::span<const std::uint32_t> wall_particle,
                  std::span<const std::uint16_t> wall_index, std::size_t first_wall,
                  std::size_t second_wall);

} // namespace tdem
