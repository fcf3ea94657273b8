#pragma once

#include "tdem/core/Material.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace tdem {

/// Constants of one material pair, mixed once at set-up (docs/models.md, "Material-pair
/// constants").
struct ContactParameters {
    double effective_modulus = 0.0;       ///< E*: 1/E* = (1-s_i^2)/E_i + (1-s_j^2)/E_j [Pa]
    double effective_shear_modulus = 0.0; ///< G*: 1/G* = 2(2-s_i)(1+s_i)/E_i + ... [Pa]
    double damping_ratio = 0.0; ///< alpha = -sqrt(5) ln e / sqrt(pi^2 + ln^2 e) (Eq. 29) [-]
    double friction = 0.0;      ///< mu; the smaller of the two materials' [-]
};

/// What the Hertz-Mindlin kernel multiplies by, derived once per material pair so the pair loop
/// spends no square root or division on constants.
struct ContactConstants {
    double normal_factor = 0.0; ///< 4/3 E*: K_n = normal_factor sqrt(R*) [Pa]
    double shear_factor = 0.0;  ///< 8 G*: K_t = shear_factor sqrt(R* d) [Pa]
    double damping_ratio = 0.0; ///< alpha: eta_n = alpha sqrt(m* K_n sqrt(d)) [-]
    /// alpha sqrt(2/3 shear_factor / normal_factor): eta_t = this sqrt(m* K_n sqrt(d)), the same
    /// root as eta_n, since K_t / (K_n sqrt(d)) = shear_factor / normal_factor [-]
    double tangential_damping = 0.0;
    double friction = 0.0; ///< mu [-]

    ContactConstants() = default;
    explicit ContactConstants(const ContactParameters& p) noexcept;
};

/// Restitution e in (0, 1] -> the paper's damping factor alpha (Eq. 29); 0 for e = 1.
double dampingRatio(double restitution) noexcept;

/// Mixes two materials. Restitution of a pair is the smaller one's, as is friction (a glass bead
/// on a rubber wall damps like rubber).
ContactParameters mixMaterials(const Material& a, const Material& b) noexcept;

/// All material pairs, indexed by (type i, type j); symmetric.
class ContactTable {
public:
    ContactTable() = default;
    explicit ContactTable(std::span<const Material> materials);

    const ContactParameters& operator()(std::uint16_t a, std::uint16_t b) const noexcept {
        return m_pairs[static_cast<std::size_t>(a) * m_types + b];
    }
    /// The same pair's derived constants.
    const ContactConstants& constants(std::uint16_t a, std::uint16_t b) const noexcept {
        return m_constants[static_cast<std::size_t>(a) * m_types + b];
    }
    std::size_t types() const noexcept { return m_types; }
    /// Every pair's constants, pair (a, b) at a * types() + b.
    std::span<const ContactConstants> allConstants() const noexcept { return m_constants; }

private:
    std::size_t m_types = 0;
    std::vector<ContactParameters> m_pairs;
    std::vector<ContactConstants> m_constants;
};

} // namespace tdem
