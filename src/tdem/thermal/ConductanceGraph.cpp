#include "tdem/thermal/ConductanceGraph.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/thermal/ParallelThreshold.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>

namespace tdem {

namespace {

std::uint64_t nextStamp() noexcept {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

/// Copies `source` into `target`, keeping target's capacity; returns whether anything differed.
template <class T>
bool assignTracked(std::vector<T>& target, std::span<const T> source) {
    if (target.size() != source.size()) {
        target.assign(source.begin(), source.end());
        return true;
    }
    bool changed = false;
    for (std::size_t k = 0; k < source.size(); ++k) {
        changed = changed || target[k] != source[k];
        target[k] = source[k];
    }
    return changed;
}

/// The solid path of one pair: zero for a pair that does not touch (a gas-only link).
template <ConductanceLawType Law>
double solidPairConductance(const Law& law, double radius_factor, double ri, double rj,
                            double kappa_i, double kappa_j, double overlap) noexcept {
    const double effective_radius = ri * rj / (ri + rj);
    const double a = std::sqrt(radius_factor * effective_radius * std::max(overlap, 0.0));
    return 1.0 / (law.halfResistance(kappa_i, a) + law.halfResistance(kappa_j, a));
}

/// The paths beside the solid contact: the gas lens and radiation (either may be null).
struct GapPaths {
    const GasConductance* gas = nullptr;
    const RadiationExchange* radiation = nullptr;

    bool none() const noexcept { return gas == nullptr && radiation == nullptr; }
};

/// One pass over all pairs for one law: the only place a law is called per pair contact. Writes
/// the conductances and returns whether any differs from what was there. Without a gas or
/// radiation every pair touches and the pass is the solid law alone.
template <ConductanceLawType Law>
bool pairConductances(const Law& law, double radius_factor, GapPaths paths,
                      const Particles& particles, std::span<const Material> materials,
                      const PairContacts& pairs, std::vector<double>& conductance) {
    const std::int64_t count = static_cast<std::int64_t>(pairs.size());
    bool changed = false;
#pragma omp parallel for schedule(static)                                                          \
    reduction(||                                                                                   \
              : changed) if (count >= thermal_parallel_min_items)
    for (std::int64_t c = 0; c < count; ++c) {
        const std::uint32_t i = pairs.i[c];
        const std::uint32_t j = pairs.j[c];
        const double ri = particles.radius[i];
        const double rj = particles.radius[j];
        const double overlap = pairs.overlap[c];
        const Material& mi = materials[particles.material[i]];
        const Material& mj = materials[particles.material[j]];
        const double kappa_i = mi.conductivity;
        const double kappa_j = mj.conductivity;
        double k = 0.0;
        if (paths.none()) {
            k = solidPairConductance(law, radius_factor, ri, rj, kappa_i, kappa_j, overlap);
        } else {
            k = overlap > 0.0
                    ? solidPairConductance(law, radius_factor, ri, rj, kappa_i, kappa_j, overlap)
                    : 0.0;
            if (paths.gas != nullptr) {
                k += paths.gas->pair(ri, rj, kappa_i, kappa_j, -overlap);
            }
            if (paths.radiation != nullptr) {
                k += paths.radiation->pair(ri, rj, mi.emissivity, mj.emissivity, -overlap);
            }
        }
        changed = changed || conductance[c] != k;
        conductance[c] = k;
    }
    return changed;
}

template <ConductanceLawType Law>
double wallConductance(const Law& law, double radius_factor, GapPaths paths, double radius,
                       const Material& material, double overlap) noexcept {
    // A wall is a body of infinite radius: R* = R_i.
    const auto solid = [&] {
        const double a = std::sqrt(radius_factor * radius * std::max(overlap, 0.0));
        return 1.0 / law.halfResistance(material.conductivity, a);
    };
    if (paths.none()) {
        return solid();
    }
    double k = overlap > 0.0 ? solid() : 0.0;
    if (paths.gas != nullptr) {
        k += paths.gas->wall(radius, material.conductivity, -overlap);
    }
    if (paths.radiation != nullptr) {
        k += paths.radiation->wall(radius, material.emissivity, -overlap);
    }
    return k;
}

} // namespace

void ConductanceGraph::build(const Particles& particles, std::span<const Material> materials,
                             const PairContacts& pairs, const WallContacts& wall_contacts,
                             std::span<const WallThermalCondition> wall_conditions,
                             const ConductanceSettings& settings) {
    const std::size_t n = particles.size();
    for (std::size_t p = 0; p < n; ++p) {
        if (particles.material[p] >= materials.size()) {
            throw Error(fmt::format("particle {} uses material {} but only {} are defined", p,
                                    particles.material[p], materials.size()));
        }
    }
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        if (pairs.i[c] >= n || pairs.j[c] >= n || pairs.i[c] == pairs.j[c]) {
            throw Error(fmt::format("pair contact {} joins particles {} and {}, but there are {}",
                                    c, pairs.i[c], pairs.j[c], n));
        }
    }

    bool structure_changed = n != m_particle_count;
    m_particle_count = n;
    structure_changed = assignTracked<std::uint32_t>(m_pair_i, pairs.i) || structure_changed;
    structure_changed = assignTracked<std::uint32_t>(m_pair_j, pairs.j) || structure_changed;
    bool values_changed = structure_changed;
    if (m_pair_conductance.size() != pairs.size()) {
        m_pair_conductance.resize(pairs.size());
        values_changed = true;
    }
    m_wall_conditions.assign(wall_conditions.begin(), wall_conditions.end());

    const double radius_factor =
        contactRadiusFactor(contactRadiusModelFor(settings.law, settings.contact_radius));
    const std::optional<GasConductance> gas_path =
        settings.gas ? std::optional<GasConductance>(*settings.gas) : std::nullopt;
    const GapPaths paths{gas_path ? &*gas_path : nullptr,
                         settings.radiation ? &*settings.radiation : nullptr};
    std::visit(
        [&](const auto& law) {
            values_changed = pairConductances(law, radius_factor, paths, particles, materials,
                                              pairs, m_pair_conductance) ||
                             values_changed;

            // Wall links are few (a wall layer); a serial pass keeps them in contact order.
            std::size_t l = 0;
            for (std::size_t c = 0; c < wall_contacts.size(); ++c) {
                const std::uint16_t w = wall_contacts.wall[c];
                const std::uint32_t p = wall_contacts.particle[c];
                if (w >= wall_conditions.size()) {
                    throw Error(fmt::format("a contact with wall {} but thermal conditions are "
                                            "given for {} walls",
                                            w, wall_conditions.size()));
                }
                if (p >= n) {
                    throw Error(fmt::format("wall contact {} names particle {}, but there are {}",
                                            c, p, n));
                }
                if (!wall_conditions[w].isothermal) {
                    continue;
                }
                const double k =
                    wallConductance(law, radius_factor, paths, particles.radius[p],
                                    materials[particles.material[p]], wall_contacts.overlap[c]);
                if (l == m_wall_particle.size()) {
                    m_wall_particle.push_back(p);
                    m_wall_index.push_back(w);
                    m_wall_conductance.push_back(k);
                    values_changed = true;
                } else {
                    values_changed = values_changed || m_wall_particle[l] != p ||
                                     m_wall_index[l] != w || m_wall_conductance[l] != k;
                    m_wall_particle[l] = p;
                    m_wall_index[l] = w;
                    m_wall_conductance[l] = k;
                }
                ++l;
            }
            if (l != m_wall_particle.size()) {
                values_changed = true;
                m_wall_particle.resize(l);
                m_wall_index.resize(l);
                m_wall_conductance.resize(l);
            }
        },
        settings.law);

    if (structure_changed) {
        m_structure_stamp = nextStamp();
    }
    if (values_changed) {
        m_value_stamp = nextStamp();
    }
    buildIncidence();
}

void ConductanceGraph::buildIncidence() {
    const std::size_t n = m_particle_count;
    const std::size_t pair_count = pairCount();
    m_offsets.assign(n + 1, 0);
    for (std::size_t c = 0; c < pair_count; ++c) {
        ++m_offsets[m_pair_i[c] + 1];
        ++m_offsets[m_pair_j[c] + 1];
    }
    for (const std::uint32_t p : m_wall_particle) {
        ++m_offsets[p + 1];
    }
    for (std::size_t p = 0; p < n; ++p) {
        m_offsets[p + 1] += m_offsets[p];
    }
    const std::size_t entries = m_offsets[n];
    m_links.resize(entries);
    m_signs.resize(entries);
    m_cursor.assign(m_offsets.begin(), m_offsets.end() - 1);
    for (std::size_t c = 0; c < pair_count; ++c) {
        const std::uint32_t i = m_pair_i[c];
        const std::uint32_t j = m_pair_j[c];
        m_links[m_cursor[i]] = static_cast<std::uint32_t>(c);
        m_signs[m_cursor[i]++] = 1.0;
        m_links[m_cursor[j]] = static_cast<std::uint32_t>(c);
        m_signs[m_cursor[j]++] = -1.0;
    }
    for (std::size_t l = 0; l < wallLinkCount(); ++l) {
        const std::uint32_t p = m_wall_particle[l];
        m_links[m_cursor[p]] = static_cast<std::uint32_t>(pair_count + l);
        m_signs[m_cursor[p]++] = 1.0;
    }

    m_total_conductance.resize(n);
    const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= thermal_parallel_min_items)
    for (std::int64_t p = 0; p < count; ++p) {
        double sum = 0.0;
        for (std::uint32_t e = m_offsets[p]; e < m_offsets[p + 1]; ++e) {
            const std::uint32_t link = m_links[e];
            sum += link < pair_count ? m_pair_conductance[link]
                                     : m_wall_conductance[link - pair_count];
        }
        m_total_conductance[p] = sum;
    }
}

} // namespace tdem
