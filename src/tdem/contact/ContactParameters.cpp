#include "tdem/contact/ContactParameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tdem {

double dampingRatio(double restitution) noexcept {
    const double log_e = std::log(restitution);
    return -std::sqrt(5.0) * log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

ContactParameters mixMaterials(const Material& a, const Material& b) noexcept {
    const double sa = a.poisson_ratio;
    const double sb = b.poisson_ratio;
    ContactParameters p;
    p.effective_modulus =
        1.0 / ((1.0 - sa * sa) / a.youngs_modulus + (1.0 - sb * sb) / b.youngs_modulus);
    p.effective_shear_modulus = 1.0 / (2.0 * (2.0 - sa) * (1.0 + sa) / a.youngs_modulus +
                                       2.0 * (2.0 - sb) * (1.0 + sb) / b.youngs_modulus);
    p.damping_ratio = dampingRatio(std::min(a.restitution, b.restitution));
    p.friction = std::min(a.friction, b.friction);
    return p;
}

ContactConstants::ContactConstants(const ContactParameters& p) noexcept
    : normal_factor(4.0 / 3.0 * p.effective_modulus), shear_factor(8.0 * p.effective_shear_modulus),
      damping_ratio(p.damping_ratio),
      tangential_damping(normal_factor > 0.0
                             ? p.damping_ratio * std::sqrt(2.0 / 3.0 * shear_factor / normal_factor)
                             : 0.0),
      friction(p.friction) {}

ContactTable::ContactTable(std::span<const Material> materials)
    : m_types(materials.size()), m_pairs(materials.size() * materials.size()) {
    for (std::size_t a = 0; a < m_types; ++a) {
        for (std::size_t b = 0; b < m_types; ++b) {
            m_pairs[a * m_types + b] = mixMaterials(materials[a], materials[b]);
        }
    }
    m_constants.reserve(m_pairs.size());
    for (const ContactParameters& p : m_pairs) {
        m_constants.emplace_back(p);
    }
}

} // namespace tdem
