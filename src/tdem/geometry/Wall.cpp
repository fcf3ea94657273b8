#include "tdem/geometry/Wall.hpp"

namespace tdem {

Walls cylinderContainer(double radius, std::optional<double> plate_z, std::uint16_t material) {
    Walls walls;
    walls.walls.push_back(
        {"bottom", PlaneWall{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {}}, material, {}});
    walls.walls.push_back({"side", CylinderWall{0.0, 0.0, radius}, material, {}});
    if (plate_z) {
        walls.walls.push_back(
            {"plate", PlaneWall{{0.0, 0.0, *plate_z}, {0.0, 0.0, -1.0}, {}}, material, {}});
    }
    return walls;
}

} // namespace tdem
