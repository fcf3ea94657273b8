#include "tdem/core/Material.hpp"

#include <cmath>

namespace tdem {

double rayleighTime(const Material& material, double radius) noexcept {
    return std::numbers::pi * radius * std::sqrt(material.density / material.shearModulus()) /
           (0.1631 * material.poisson_ratio + 0.8766);
}

} // namespace tdem
