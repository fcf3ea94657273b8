#pragma once

#include "tdem/core/Vec3.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace tdem {

/// An infinite plane. Particles live on the side the unit `normal` points to. `velocity` is
/// prescribed (a moving plate); the wall does not respond to forces.
struct PlaneWall {
    Vec3 point;
    Vec3 normal{0.0, 0.0, 1.0};
    Vec3 velocity;
};

/// The inside of a vertical (z-parallel) cylinder of infinite height.
struct CylinderWall {
    double center_x = 0.0;
    double center_y = 0.0;
    double radius = 0.0;
};

/// The closed set of wall shapes. A new shape is one alternative here and one overload of
/// wallContact(); the contact pass dispatches once per wall, not per particle.
using WallShape = std::variant<PlaneWall, CylinderWall>;

/// Contact of a sphere with a wall: overlap > 0 when touching, `normal` is the unit vector from
/// the wall towards the sphere centre, `contact_velocity` the wall's surface velocity.
struct WallContactGeometry {
    double overlap = 0.0;
    Vec3 normal;
    Vec3 contact_velocity;
};

inline WallContactGeometry wallContact(const PlaneWall& wall, const Vec3& centre,
                                       double radius) noexcept {
    const double distance = dot(centre - wall.point, wall.normal);
    return {radius - distance, wall.normal, wall.velocity};
}

inline WallContactGeometry wallContact(const CylinderWall& wall, const Vec3& centre,
                                       double radius) noexcept {
    const double dx = centre.x - wall.center_x;
    const double dy = centre.y - wall.center_y;
    const double r = std::sqrt(dx * dx + dy * dy);
    // On the axis the normal is undefined but the sphere cannot touch (radius < wall radius).
    const Vec3 inward = r > 0.0 ? Vec3{-dx / r, -dy / r, 0.0} : Vec3{1.0, 0.0, 0.0};
    return {r + radius - wall.radius, inward, Vec3{}};
}

/// A wall of the container: shape, material, and the force the particles exert on it (summed
/// over its contacts each step, e.g. the plate load).
struct Wall {
    std::string name;
    WallShape shape;
    std::uint16_t material = 0;
    Vec3 force;

    // std::visit throws only on a valueless variant, which one of plain shapes never becomes.
    // NOLINTNEXTLINE(bugprone-exception-escape)
    WallContactGeometry contact(const Vec3& centre, double radius) const noexcept {
        return std::visit([&](const auto& s) { return wallContact(s, centre, radius); }, shape);
    }
};

/// The walls of a simulation, in a fixed order (forces are summed in that order).
struct Walls {
    std::vector<Wall> walls;

    std::size_t size() const noexcept { return walls.size(); }
    /// Index of the wall called `name`, if any.
    std::optional<std::size_t> find(const std::string& name) const noexcept {
        for (std::size_t w = 0; w < walls.size(); ++w) {
            if (walls[w].name == name) {
                return w;
            }
        }
        return std::nullopt;
    }
    /// Advances prescribed wall motion by dt.
    void move(double dt) noexcept {
        for (Wall& wall : walls) {
            if (auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
                plane->point += plane->velocity * dt;
            }
        }
    }
};

/// The paper's container: bottom plane at z = 0, cylinder of radius `radius` on the z axis, and
/// optionally the top plate at `plate_z` (normal pointing down). Names: "bottom", "side", "plate".
Walls cylinderContainer(double radius, std::optional<double> plate_z, std::uint16_t material = 0);

} // namespace tdem
