#include "tdem/parallel/DistributedHeat.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/parallel/Distribute.hpp"
#include "tdem/parallel/DistributedDem.hpp"
#include "tdem/parallel/IdOrderSum.hpp"
#include "tdem/parallel/ParticlePacking.hpp"
#include "tdem/solver/HeatStability.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <numeric>

namespace tdem {

namespace {

/// One value of one particle (a wall link's flow, a temperature), keyed for a sum in id order.
struct IdRecord {
    std::uint32_t id;
    std::uint32_t key; ///< the wall (wall links), the cluster (floating particles), or 0
    double a;
    double b;
    double c;
};

/// Every rank's records on every rank, ordered by id (a stable sort: one particle's records
/// keep their order, walls ascending).
std::vector<IdRecord> allRecords(const Communicator& comm, const std::vector<IdRecord>& mine) {
    Bytes bytes;
    for (const IdRecord& r : mine) {
        appendBytes(bytes, r);
    }
    const std::vector<Bytes> in =
        comm.allToAll(std::vector<Bytes>(static_cast<std::size_t>(comm.size()), bytes));
    std::vector<IdRecord> all;
    for (const Bytes& part : in) {
        for (std::size_t at = 0; at + sizeof(IdRecord) <= part.size(); at += sizeof(IdRecord)) {
            IdRecord r{};
            std::memcpy(&r, part.data() + at, sizeof(r));
            all.push_back(r);
        }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const IdRecord& l, const IdRecord& r) { return l.id < r.id; });
    return all;
}

/// Where the global first row of this rank's `count` rows lies, and the total.
int firstRow(const Communicator& comm, std::size_t count, int& total) {
    const double mine = static_cast<double>(count);
    const std::vector<double> counts = comm.allGather(std::span<const double>(&mine, 1));
    int first = 0;
    total = 0;
    for (int r = 0; r < comm.size(); ++r) {
        const int n = static_cast<int>(counts[static_cast<std::size_t>(r)]);
        first += r < comm.rank() ? n : 0;
        total += n;
    }
    return first;
}

/// Keeps the pairs with at least one local particle and the wall contacts of local particles.
void keepLocalContacts(std::size_t local, PairContacts& pairs, WallContacts& walls) {
    PairContacts kept;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        if (pairs.i[c] < local || pairs.j[c] < local) {
            kept.push(pairs.i[c], pairs.j[c], pairs.overlap[c], pairs.normal[c]);
        }
    }
    pairs = std::move(kept);
    WallContacts kept_walls;
    for (std::size_t c = 0; c < walls.size(); ++c) {
        if (walls.particle[c] < local) {
            kept_walls.particle.push_back(walls.particle[c]);
            kept_walls.wall.push_back(walls.wall[c]);
            kept_walls.overlap.push_back(walls.overlap[c]);
            kept_walls.normal.push_back(walls.normal[c]);
        }
    }
    walls = std::move(kept_walls);
}

/// GhostExchange fetches from one neighbour per axis: every slab between two cuts must be `reach`
/// wide (the outer ones reach to infinity).
void requireWideSlabs(const DomainGrid& grid, double reach) {
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double>& cuts = grid.cuts(axis);
        for (std::size_t k = 1; k < cuts.size(); ++k) {
            if (cuts[k] - cuts[k - 1] < reach) {
                throw Error(fmt::format(
                    "distributed heat: the decomposition {} cuts slabs {:.3g} m wide, less than "
                    "the contact reach {:.3g} m; run on fewer ranks for a bed this small",
                    grid.shape().text(), cuts[k] - cuts[k - 1], reach));
            }
        }
    }
}

/// What the ranks' shares say of the whole bed: the box of its centres (boundingBox() of the
/// whole bed, zero for none) and its largest radius (0 for none), the same on every rank.
struct BedExtent {
    Vec3 low;
    Vec3 high;
    double largest_radius = 0.0;
};

BedExtent extentOfShares(const Communicator& comm, const Particles& share) {
    // A share is all local (each particle on one rank, no ghosts): its box is boundingBox()'s.
    BedExtent mine;
    boundingBox(share, mine.low, mine.high);
    const std::size_t count = share.localCount();
    for (std::size_t k = 0; k < count; ++k) {
        mine.largest_radius = std::max(mine.largest_radius, share.radius[k]);
    }
    const std::array<double, 8> numbers{static_cast<double>(count),
                                        mine.low.x,
                                        mine.low.y,
                                        mine.low.z,
                                        mine.high.x,
                                        mine.high.y,
                                        mine.high.z,
                                        mine.largest_radius};
    const std::vector<double> all = comm.allGather(numbers);
    // Minima and maxima are exact: folding the ranks' boxes gives the whole bed's.
    BedExtent whole;
    bool first = true;
    for (std::size_t at = 0; at < all.size(); at += numbers.size()) {
        whole.largest_radius = std::max(whole.largest_radius, all[at + 7]);
        if (all[at] == 0.0) {
            continue; // an empty share has no box
        }
        const Vec3 low{all[at + 1], all[at + 2], all[at + 3]};
        const Vec3 high{all[at + 4], all[at + 5], all[at + 6]};
        whole.low = first ? low
                          : Vec3{std::min(whole.low.x, low.x), std::min(whole.low.y, low.y),
                                 std::min(whole.low.z, low.z)};
        whole.high = first ? high
                           : Vec3{std::max(whole.high.x, high.x), std::max(whole.high.y, high.y),
                                  std::max(whole.high.z, high.z)};
        first = false;
    }
    return whole;
}

} // namespace

DistributedHeat::DistributedHeat(const Particles& share, std::vector<Material> materials,
                                 const Walls& walls, std::vector<WallThermalCondition> conditions,
                                 HeatSettings settings, double contact_reach,
                                 std::optional<DomainGrid> grid)
    : m_materials(std::move(materials)), m_settings(std::move(settings)) {
    const BedExtent bed = extentOfShares(m_comm, share);
    // A link joins centres at most R_i + R_j + reach min(R_i, R_j) <= 2 R_max (1 + reach) apart;
    // 10 % more keeps round-off at the reach from losing one.
    const double ghost_reach = 2.2 * bed.largest_radius * (1.0 + contact_reach);
    m_grid = grid ? std::move(*grid)
                  : decompositionFor(bed.low, bed.high, m_comm.size(), std::nullopt, ghost_reach);
    requireWideSlabs(m_grid, ghost_reach);
    m_particles = sendToOwners(share, m_grid, m_comm);
    m_ghosts.build(m_particles, m_grid, m_comm, ghost_reach);
    m_particles.setDerived(m_materials);
    m_particles.heatCapacities(m_capacity);
    m_particles.heat_flow.assign(m_particles.size(), 0.0);

    findContacts(m_particles, walls, m_pairs, m_wall_contacts, contact_reach);
    keepLocalContacts(m_particles.localCount(), m_pairs, m_wall_contacts);
    m_graph.build(m_particles, m_materials, m_pairs, m_wall_contacts, conditions,
                  m_settings.conductance);
    buildLinks();

    int total = 0;
    m_row_first = firstRow(m_comm, m_particles.localCount(), total);
    std::vector<double> rows(m_particles.size(), -1.0);
    for (std::size_t k = 0; k < m_particles.localCount(); ++k) {
        rows[k] = static_cast<double>(m_row_first + static_cast<int>(k));
    }
    shareWithGhosts(rows);
    m_row.assign(rows.begin(), rows.end());
    // The serial loop's sum over the bed in id order.
    std::vector<double> sources(m_particles.localCount(), 0.0);
    if (!m_particles.heat_source.empty()) {
        std::copy_n(m_particles.heat_source.begin(), sources.size(), sources.begin());
    }
    m_source_total = sumInIdOrder(
        m_comm, std::span<const std::uint32_t>(m_particles.id.data(), sources.size()), sources);
    m_wall_heat_in.assign(m_graph.wallCount(), 0.0);
    m_wall_heat_flow.assign(m_graph.wallCount(), 0.0);
}

DistributedHeat::~DistributedHeat() = default;

void DistributedHeat::buildLinks() {
    const std::size_t local = m_particles.localCount();
    const auto offsets = m_graph.incidenceOffsets();
    const auto links = m_graph.incidenceLinks();
    const auto first = m_graph.pairFirst();
    const auto second = m_graph.pairSecond();
    const auto k = m_graph.pairConductance();
    m_link_offsets.assign(1, 0);
    m_links.clear();
    for (std::size_t p = 0; p < local; ++p) {
        const std::size_t begin = m_links.size();
        for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) {
            const std::uint32_t l = links[e];
            if (l < m_graph.pairCount()) {
                m_links.push_back({first[l] == p ? second[l] : first[l], k[l]});
            }
        }
        // The partners in id order: a sum that does not depend on the local numbering.
        std::sort(m_links.begin() + static_cast<std::ptrdiff_t>(begin), m_links.end(),
                  [&](const Link& a, const Link& b) {
                      return m_particles.id[a.partner] < m_particles.id[b.partner];
                  });
        m_link_offsets.push_back(static_cast<std::uint32_t>(m_links.size()));
    }
}

void DistributedHeat::shareWithGhosts(std::vector<double>& values) {
    const std::size_t local = m_particles.localCount();
    std::vector<double> saved = m_particles.temperature;
    std::copy(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(local),
              m_particles.temperature.begin());
    m_ghosts.update(m_particles, m_comm);
    std::copy(m_particles.temperature.begin() + static_cast<std::ptrdiff_t>(local),
              m_particles.temperature.end(), values.begin() + static_cast<std::ptrdiff_t>(local));
    m_particles.temperature = std::move(saved);
}

double DistributedHeat::heatFlowOf(std::size_t p, std::span<const double> temperature) const {
    // As computeHeatFlows: the source, the pair links, then the wall links (wall order).
    double sum = m_particles.heat_source.empty() ? 0.0 : m_particles.heat_source[p];
    for (std::uint32_t e = m_link_offsets[p]; e < m_link_offsets[p + 1]; ++e) {
        sum += m_links[e].conductance * (temperature[m_links[e].partner] - temperature[p]);
    }
    const auto offsets = m_graph.incidenceOffsets();
    const auto links = m_graph.incidenceLinks();
    const std::size_t pairs = m_graph.pairCount();
    for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) {
        if (links[e] >= pairs) {
            const std::size_t l = links[e] - pairs;
            sum += m_graph.wallLinkConductance()[l] *
                   (m_graph.wallLinkTemperature(l) - temperature[p]);
        }
    }
    return sum;
}

void DistributedHeat::finishStep(double dt, std::span<const double> booked) {
    const std::size_t local = m_particles.localCount();
    for (std::size_t p = 0; p < local; ++p) {
        m_particles.heat_flow[p] = heatFlowOf(p, booked);
    }
    const auto wall_particle = m_graph.wallLinkParticle();
    const auto k_wall = m_graph.wallLinkConductance();
    for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
        m_pending_flow.push_back(k_wall[l] *
                                 (m_graph.wallLinkTemperature(l) - booked[wall_particle[l]]));
    }
    m_pending_dt.push_back(dt);
    if (m_pending_dt.size() == kStepsPerBooking) {
        bookWallFlows();
    }
    if (m_particles.variableHeatCapacity()) {
        heatThroughEnthalpy(m_particles, local, dt);
    } else {
        for (std::size_t p = 0; p < local; ++p) {
            m_particles.temperature[p] += dt * m_particles.heat_flow[p] / m_capacity[p];
        }
    }
    m_source_heat_in += dt * m_source_total;
    m_time += dt;
}

void DistributedHeat::checkStability(double dt) {
    if (m_stable_dt < 0.0) {
        m_stable_dt = explicitBound();
    }
    if (dt <= m_stable_dt) {
        return;
    }
    const std::string message = unstableExplicitStepMessage(dt, m_stable_dt);
    if (m_settings.stability == StabilityPolicy::refuse) {
        throw Error(message);
    }
    if (m_comm.rank() == 0 && m_settings.warn) {
        m_settings.warn(message);
    }
    m_stable_dt = std::numeric_limits<double>::infinity(); // warned once
}

void DistributedHeat::solveImplicit(double dt, double theta, std::vector<double>& booked) {
    const std::size_t local = m_particles.localCount();
    const double tdt = theta * dt;
    if (!m_implicit || m_implicit_scaled_dt != tdt) {
        DistributedRows rows;
        rows.first = m_row_first;
        const auto total = m_graph.totalConductance();
        std::vector<int> columns;
        std::vector<double> values;
        for (std::size_t p = 0; p < local; ++p) {
            columns.assign(1, m_row[p]);
            values.assign(1, m_capacity[p] / tdt + total[p]);
            for (std::uint32_t e = m_link_offsets[p]; e < m_link_offsets[p + 1]; ++e) {
                columns.push_back(m_row[m_links[e].partner]);
                values.push_back(-m_links[e].conductance);
            }
            rows.addRow(columns, values);
        }
        m_implicit = std::make_unique<HyprePcg>(rows);
        m_implicit_scaled_dt = tdt;
    }
    std::vector<double> rhs(local);
    for (std::size_t p = 0; p < local; ++p) {
        rhs[p] = m_capacity[p] / tdt * m_particles.temperature[p] +
                 (m_particles.heat_source.empty() ? 0.0 : m_particles.heat_source[p]);
    }
    const auto wall_particle = m_graph.wallLinkParticle();
    for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
        rhs[wall_particle[l]] += m_graph.wallLinkConductance()[l] * m_graph.wallLinkTemperature(l);
    }
    booked = m_particles.temperature;
    m_last_solve = m_implicit->solve(rhs, std::span<double>(booked.data(), local));
    shareWithGhosts(booked);
}

void DistributedHeat::step(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw Error(fmt::format("heat time step must be positive and finite, got {}", dt));
    }
    if (m_graph.variesWithTemperature() || m_particles.variableHeatCapacity()) {
        // HeatSolver's lagging: conductances and capacities at the step's start temperatures,
        // the ghosts' included.
        m_ghosts.update(m_particles, m_comm);
        m_particles.heatCapacities(m_capacity);
        evaluateConductances();
    }
    switch (m_settings.method) {
    case HeatMethod::explicit_euler: {
        // The ghosts' temperatures of the step: one message per neighbour and axis.
        checkStability(dt);
        m_ghosts.update(m_particles, m_comm);
        // finishStep reads the booked temperatures before it moves any (as HeatSolver's).
        finishStep(dt, m_particles.temperature);
        return;
    }
    case HeatMethod::backward_euler:
    case HeatMethod::crank_nicolson: {
        std::vector<double> booked;
        solveImplicit(dt, m_settings.method == HeatMethod::backward_euler ? 1.0 : 0.5, booked);
        finishStep(dt, booked);
        return;
    }
    }
}

std::size_t DistributedHeat::advance(double duration, double max_dt) {
    if (!(duration >= 0.0) || !(max_dt > 0.0)) {
        throw Error(fmt::format("advance needs duration >= 0 and max_dt > 0, got {} and {}",
                                duration, max_dt));
    }
    // HeatSolver::advance's step count, so both take the same steps.
    const auto steps = static_cast<std::size_t>(std::ceil(duration / max_dt - 1e-9));
    for (std::size_t s = 0; s < steps; ++s) {
        step(duration / static_cast<double>(steps));
    }
    return steps;
}

std::size_t DistributedHeat::advance(Particles& whole, double duration, double max_dt) {
    const std::size_t steps = advance(duration, max_dt);
    gatherInto(whole, m_particles.temperature, m_particles.heat_flow);
    return steps;
}

std::vector<double> DistributedHeat::wallHeatFlows(std::span<const double> temperature) const {
    std::vector<IdRecord> mine;
    const auto wall_particle = m_graph.wallLinkParticle();
    const auto k_wall = m_graph.wallLinkConductance();
    for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
        const double flow =
            k_wall[l] * (m_graph.wallLinkTemperature(l) - temperature[wall_particle[l]]);
        mine.push_back({m_particles.id[wall_particle[l]], m_graph.wallLinkWall()[l], flow, 0, 0});
    }
    std::vector<double> total(m_graph.wallCount(), 0.0);
    for (const IdRecord& r : allRecords(m_comm, mine)) {
        total[r.key] += r.a;
    }
    return total;
}

void DistributedHeat::bookWallFlows() {
    // Every rank's link flows of the pending steps, on every rank: per link its id, its wall and
    // one flow per step.
    const std::size_t steps = m_pending_dt.size();
    const std::size_t links = m_graph.wallLinkCount();
    Bytes mine;
    for (std::size_t l = 0; l < links; ++l) {
        appendBytes(mine, m_particles.id[m_graph.wallLinkParticle()[l]]);
        appendBytes(mine, static_cast<std::uint32_t>(m_graph.wallLinkWall()[l]));
        for (std::size_t step = 0; step < steps; ++step) {
            appendBytes(mine, m_pending_flow[step * links + l]);
        }
    }
    const std::size_t record = 2 * sizeof(std::uint32_t) + steps * sizeof(double);
    struct LinkFlows {
        std::uint32_t id;
        std::uint32_t wall;
        const std::byte* flows;
    };
    std::vector<LinkFlows> all;
    const std::vector<Bytes> parts =
        m_comm.allToAll(std::vector<Bytes>(static_cast<std::size_t>(m_comm.size()), mine));
    for (const Bytes& part : parts) {
        for (std::size_t at = 0; at + record <= part.size(); at += record) {
            LinkFlows r{0, 0, part.data() + at + 2 * sizeof(std::uint32_t)};
            std::memcpy(&r.id, part.data() + at, sizeof(r.id));
            std::memcpy(&r.wall, part.data() + at + sizeof(r.id), sizeof(r.wall));
            all.push_back(r);
        }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const LinkFlows& a, const LinkFlows& b) { return a.id < b.id; });
    // Then, step by step, as HeatSolver books: each wall's flow summed over its links in id
    // order (the serial order of wall links, by wall and particle), times dt.
    for (std::size_t step = 0; step < steps; ++step) {
        std::fill(m_wall_heat_flow.begin(), m_wall_heat_flow.end(), 0.0);
        for (const LinkFlows& r : all) {
            double flow = 0.0;
            std::memcpy(&flow, r.flows + step * sizeof(double), sizeof(flow));
            m_wall_heat_flow[r.wall] += flow;
        }
        for (std::size_t w = 0; w < m_wall_heat_flow.size(); ++w) {
            m_wall_heat_in[w] += m_pending_dt[step] * m_wall_heat_flow[w];
        }
    }
    m_pending_flow.clear();
    m_pending_dt.clear();
}

HeatBalance DistributedHeat::balance() {
    bookWallFlows();
    HeatBalance books;
    books.time = m_time;
    books.source_heat_in = m_source_heat_in;
    books.wall_heat_flow = m_wall_heat_flow;
    books.wall_heat_in = m_wall_heat_in;
    return books;
}

void DistributedHeat::gatherInto(Particles& whole, std::span<const double> temperature,
                                 std::span<const double> heat_flow) const {
    std::vector<IdRecord> mine;
    for (std::size_t p = 0; p < m_particles.localCount(); ++p) {
        mine.push_back({m_particles.id[p], 0, temperature[p], heat_flow[p], 0.0});
    }
    const std::vector<IdRecord> all = allRecords(m_comm, mine);
    if (all.size() != whole.localCount()) {
        throw Error(fmt::format("distributed heat: {} particles gathered for a bed of {}",
                                all.size(), whole.localCount()));
    }
    whole.heat_flow.resize(whole.size());
    // Both in id order: the k-th record is the k-th particle.
    for (std::size_t k = 0; k < all.size(); ++k) {
        if (whole.id[k] != all[k].id) {
            throw Error("distributed heat: the bed's particles are not in id order");
        }
        whole.temperature[k] = all[k].a;
        whole.heat_flow[k] = all[k].b;
    }
}

template <class Joins>
void DistributedHeat::spreadLeast(const Joins& joins, std::vector<std::vector<double>>& channels) {
    // Within a rank the components are found at once (union-find over its pairs, ghosts
    // included); the values then cross the cuts through the ghosts until no rank lowers any.
    const std::size_t n = m_particles.size();
    const std::size_t local = m_particles.localCount();
    std::vector<std::uint32_t> root(n);
    std::iota(root.begin(), root.end(), 0u);
    const auto find = [&root](std::uint32_t p) {
        while (root[p] != p) {
            root[p] = root[root[p]];
            p = root[p];
        }
        return p;
    };
    for (std::size_t l = 0; l < m_graph.pairCount(); ++l) {
        if (joins(l)) {
            const std::uint32_t a = find(m_graph.pairFirst()[l]);
            const std::uint32_t b = find(m_graph.pairSecond()[l]);
            root[std::max(a, b)] = std::min(a, b);
        }
    }
    std::vector<double> least(n);
    while (true) {
        double lowered = 0.0;
        for (std::vector<double>& value : channels) {
            value.resize(n);
            shareWithGhosts(value);
            std::fill(least.begin(), least.end(), std::numeric_limits<double>::infinity());
            for (std::uint32_t p = 0; p < n; ++p) {
                least[find(p)] = std::min(least[find(p)], value[p]);
            }
            for (std::uint32_t p = 0; p < local; ++p) {
                lowered = least[find(p)] < value[p] ? 1.0 : lowered;
                value[p] = least[find(p)];
            }
        }
        if (m_comm.maxOf(lowered) == 0.0) {
            return;
        }
    }
}

std::vector<double> DistributedHeat::clusterLabels() {
    // Each particle takes the least label of its cluster (joined by conducting pairs): -1 where
    // an isothermal wall conducts into it, else its id.
    std::vector<std::vector<double>> label(1, std::vector<double>(m_particles.size(), 0.0));
    for (std::size_t p = 0; p < m_particles.localCount(); ++p) {
        label[0][p] = static_cast<double>(m_particles.id[p]);
    }
    for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
        if (m_graph.wallLinkConductance()[l] > 0.0) {
            label[0][m_graph.wallLinkParticle()[l]] = -1.0;
        }
    }
    spreadLeast([this](std::size_t l) { return m_graph.pairConductance()[l] > 0.0; }, label);
    return std::move(label[0]);
}

WallPath DistributedHeat::wallPath(std::size_t first_wall, std::size_t second_wall) {
    // Channel w is -1 where the particle (then, spread, its component) touches wall w, else 0:
    // the least over a component is its OR, as serial wallPath's flags at a component's root.
    const std::size_t local = m_particles.localCount();
    std::vector<std::vector<double>> touches(2, std::vector<double>(m_particles.size(), 0.0));
    for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
        const std::uint16_t wall = m_graph.wallLinkWall()[l];
        if (wall == first_wall || wall == second_wall) {
            touches[wall == first_wall ? 0 : 1][m_graph.wallLinkParticle()[l]] = -1.0;
        }
    }
    std::vector<std::uint64_t> counts(3, 0);
    for (std::size_t p = 0; p < local; ++p) {
        counts[0] += touches[0][p] < 0.0 ? 1 : 0;
        counts[1] += touches[1][p] < 0.0 ? 1 : 0;
    }
    spreadLeast([](std::size_t) { return true; }, touches);
    for (std::size_t p = 0; p < local; ++p) {
        counts[2] += touches[0][p] < 0.0 && touches[1][p] < 0.0 ? 1 : 0;
    }
    const std::vector<std::uint64_t> total = m_comm.sumOf(counts);
    WallPath path;
    path.touching_first = static_cast<std::size_t>(total[0]);
    path.touching_second = static_cast<std::size_t>(total[1]);
    path.connected = static_cast<std::size_t>(total[2]);
    return path;
}

double DistributedHeat::explicitBound() const {
    const auto offsets = m_graph.incidenceOffsets();
    const auto links = m_graph.incidenceLinks();
    const std::size_t pairs = m_graph.pairCount();
    double bound = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < m_particles.localCount(); ++p) {
        // The serial network lists a particle's pairs by ascending partner, then its walls.
        double total = 0.0;
        for (std::uint32_t e = m_link_offsets[p]; e < m_link_offsets[p + 1]; ++e) {
            total += m_links[e].conductance;
        }
        for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) {
            total += links[e] >= pairs ? m_graph.wallLinkConductance()[links[e] - pairs] : 0.0;
        }
        if (total > 0.0) {
            bound = std::min(bound, m_particles.heatCapacityOf(p) / total);
        }
    }
    return -m_comm.maxOf(-bound);
}

Particles DistributedHeat::bedOnRoot(std::span<const double> temperature) const {
    Particles mine = m_particles;
    std::copy(temperature.begin(), temperature.end(), mine.temperature.begin());
    return gatherById(mine, m_comm);
}

void DistributedHeat::setFloatingTemperatures(std::span<const double> label,
                                              std::vector<double>& temperature) {
    std::vector<IdRecord> mine;
    for (std::size_t p = 0; p < m_particles.localCount(); ++p) {
        if (label[p] >= 0.0) {
            mine.push_back({m_particles.id[p], static_cast<std::uint32_t>(label[p]),
                            m_capacity[p] * m_particles.temperature[p], m_capacity[p],
                            m_particles.heat_source.empty() ? 0.0 : m_particles.heat_source[p]});
        }
    }
    // As solveSteadyState: each cluster's heat, capacity and source summed in id order.
    std::vector<IdRecord> clusters;
    for (const IdRecord& r : allRecords(m_comm, mine)) {
        const auto at = std::find_if(clusters.begin(), clusters.end(),
                                     [&](const IdRecord& c) { return c.key == r.key; });
        if (at == clusters.end()) {
            clusters.push_back(r);
        } else {
            at->a += r.a;
            at->b += r.b;
            at->c += r.c;
        }
    }
    for (const IdRecord& c : clusters) {
        if (c.c != 0.0) {
            throw Error(fmt::format("particle {} belongs to a cluster that touches no isothermal "
                                    "wall but has a net heat source of {} W: it has no steady "
                                    "state",
                                    c.key, c.c));
        }
    }
    for (std::size_t p = 0; p < m_particles.localCount(); ++p) {
        if (label[p] >= 0.0) {
            const auto key = static_cast<std::uint32_t>(label[p]);
            const auto c = std::find_if(clusters.begin(), clusters.end(),
                                        [&](const IdRecord& r) { return r.key == key; });
            temperature[p] = c->a / c->b;
        }
    }
}

std::unique_ptr<HyprePcg> DistributedHeat::steadyMatrix(std::span<const double> label,
                                                        std::vector<double>& row) {
    const std::size_t local = m_particles.localCount();
    std::size_t anchored = 0;
    for (std::size_t p = 0; p < local; ++p) {
        anchored += label[p] < 0.0 ? 1 : 0;
    }
    int total = 0;
    int next = firstRow(m_comm, anchored, total);
    DistributedRows rows;
    rows.first = next;
    row.assign(m_particles.size(), -1.0);
    for (std::size_t p = 0; p < local; ++p) {
        row[p] = label[p] < 0.0 ? static_cast<double>(next++) : -1.0;
    }
    shareWithGhosts(row);
    if (total == 0) {
        return nullptr;
    }
    const auto conductance = m_graph.totalConductance();
    std::vector<int> columns;
    std::vector<double> values;
    for (std::size_t p = 0; p < local; ++p) {
        if (row[p] < 0.0) {
            continue;
        }
        columns.assign(1, static_cast<int>(row[p]));
        values.assign(1, conductance[p]);
        for (std::uint32_t e = m_link_offsets[p]; e < m_link_offsets[p + 1]; ++e) {
            if (row[m_links[e].partner] >= 0.0) {
                columns.push_back(static_cast<int>(row[m_links[e].partner]));
                values.push_back(-m_links[e].conductance);
            }
        }
        rows.addRow(columns, values);
    }
    return std::make_unique<HyprePcg>(rows);
}

std::vector<double> DistributedHeat::steadyTemperatures(std::span<const double> label) {
    const std::size_t local = m_particles.localCount();
    std::vector<double> temperature = m_particles.temperature;
    setFloatingTemperatures(label, temperature);
    std::vector<double> row;
    const std::unique_ptr<HyprePcg> solver = steadyMatrix(label, row);
    if (solver) {
        std::vector<double> rhs;
        std::vector<double> x;
        std::vector<std::size_t> slot(local, 0); // where an anchored particle's row is here
        for (std::size_t p = 0; p < local; ++p) {
            if (row[p] >= 0.0) {
                slot[p] = rhs.size();
                rhs.push_back(m_particles.heat_source.empty() ? 0.0 : m_particles.heat_source[p]);
                x.push_back(m_particles.temperature[p]);
            }
        }
        // A conducting wall link anchors its particle, so it has a row.
        const auto wall_particle = m_graph.wallLinkParticle();
        for (std::size_t l = 0; l < m_graph.wallLinkCount(); ++l) {
            if (row[wall_particle[l]] >= 0.0) {
                rhs[slot[wall_particle[l]]] +=
                    m_graph.wallLinkConductance()[l] * m_graph.wallLinkTemperature(l);
            }
        }
        m_last_solve = solver->solve(rhs, x);
        for (std::size_t p = 0, k = 0; p < local; ++p) {
            if (row[p] >= 0.0) {
                temperature[p] = x[k++];
            }
        }
    }
    shareWithGhosts(temperature);
    return temperature;
}

void DistributedHeat::evaluateConductances() {
    m_graph.evaluateAt(m_particles);
    buildLinks();
    m_implicit.reset();
    m_stable_dt = -1.0;
}

SteadyState DistributedHeat::solveSteady(Particles& whole) {
    std::vector<double> temperature;
    std::vector<double> heat_flow;
    SteadyState result = solveSteady(temperature, &heat_flow);
    gatherInto(whole, temperature, heat_flow);
    return result;
}

SteadyState DistributedHeat::solveSteady(std::vector<double>& local_temperature,
                                         std::vector<double>* heat_flow) {
    const std::size_t local = m_particles.localCount();
    const std::vector<double> label = clusterLabels();
    std::vector<double> temperature = steadyTemperatures(label);
    SteadyState result;
    const std::vector<double> start = m_particles.temperature;
    if (m_graph.variesWithTemperature()) {
        // solveSteadyState's Picard iterations and stopping rule, each change the maximum over
        // the ranks (so every rank stops at the same iteration).
        double scale = 0.0;
        for (std::size_t p = 0; p < local; ++p) {
            scale = std::max(scale, std::abs(m_particles.temperature[p]));
        }
        scale = m_comm.maxOf(scale);
        double last_change = std::numeric_limits<double>::infinity();
        for (std::size_t iteration = 1;; ++iteration) {
            if (iteration > kMostPicardIterations) {
                throw Error(fmt::format("the steady solve with temperature-dependent "
                                        "conductivities did not converge in {} Picard iterations "
                                        "(last change {} K)",
                                        kMostPicardIterations, last_change));
            }
            m_particles.temperature = temperature;
            evaluateConductances();
            temperature = steadyTemperatures(label);
            result.picard_iterations = iteration;
            double change = 0.0;
            for (std::size_t p = 0; p < local; ++p) {
                change = std::max(change, std::abs(temperature[p] - m_particles.temperature[p]));
            }
            change = m_comm.maxOf(change);
            if (change <= kPicardTolerance * scale ||
                (change >= last_change && change <= kPicardRoundOff * scale)) {
                break;
            }
            last_change = change;
        }
    }
    if (heat_flow) {
        heat_flow->resize(local);
        for (std::size_t p = 0; p < local; ++p) {
            (*heat_flow)[p] = heatFlowOf(p, temperature);
        }
    }
    result.wall_heat_flow = wallHeatFlows(temperature);
    result.source_heat_flow = m_source_total;
    std::uint64_t floating = 0;
    for (std::size_t p = 0; p < local; ++p) {
        floating += label[p] >= 0.0 ? 1 : 0;
    }
    result.floating_particles =
        static_cast<std::size_t>(m_comm.sumOf(std::span<const std::uint64_t>(&floating, 1))[0]);
    local_temperature.assign(temperature.begin(),
                             temperature.begin() + static_cast<std::ptrdiff_t>(local));
    if (m_graph.variesWithTemperature()) { // the transient starts from the bed's temperatures
        m_particles.temperature = start;
        evaluateConductances();
    }
    return result;
}

} // namespace tdem
