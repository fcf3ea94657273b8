#include "BenchBed.hpp"

#include "tdem/contact/ContactGeometry.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/neighbor/ContactSearch.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <omp.h>
#include <random>
#include <sstream>

namespace tdem::bench {
namespace {

/// Spheres bucketed in cubic cells of one diameter over a box: a point is inside a sphere only if
/// that sphere's centre is in the point's cell or one of the 26 around it. Used for insertion and
/// for sampling the solid fraction; the neighbour list under test is deliberately not used here.
class SphereBuckets {
public:
    SphereBuckets(const Vec3& lo, const Vec3& hi, double cell)
        : m_lo(lo),
          m_cell(cell), m_dims{cells(hi.x - lo.x), cells(hi.y - lo.y), cells(hi.z - lo.z)},
          m_buckets(static_cast<std::size_t>(m_dims[0]) * m_dims[1] * m_dims[2]) {}

    void insert(std::uint32_t index, const Vec3& centre) {
        m_buckets[bucket(coords(centre))].push_back(index);
    }

    /// True when f(index) is true for some sphere index near `point`.
    template <class F> bool anyNear(const Vec3& point, F&& f) const {
        const std::array<int, 3> c = coords(point);
        for (int z = std::max(c[2] - 1, 0); z <= std::min(c[2] + 1, m_dims[2] - 1); ++z) {
            for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, m_dims[1] - 1); ++y) {
                for (int x = std::max(c[0] - 1, 0); x <= std::min(c[0] + 1, m_dims[0] - 1); ++x) {
                    for (const std::uint32_t k : m_buckets[bucket({x, y, z})]) {
                        if (f(k)) {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    }

private:
    int cells(double extent) const {
        return std::max(1, static_cast<int>(std::ceil(extent / m_cell)));
    }
    std::array<int, 3> coords(const Vec3& p) const {
        const Vec3 r = (p - m_lo) / m_cell;
        return {std::clamp(static_cast<int>(std::floor(r.x)), 0, m_dims[0] - 1),
                std::clamp(static_cast<int>(std::floor(r.y)), 0, m_dims[1] - 1),
                std::clamp(static_cast<int>(std::floor(r.z)), 0, m_dims[2] - 1)};
    }
    std::size_t bucket(const std::array<int, 3>& c) const {
        return (static_cast<std::size_t>(c[2]) * m_dims[1] + c[1]) * m_dims[0] + c[0];
    }

    Vec3 m_lo;
    double m_cell;
    std::array<int, 3> m_dims;
    std::vector<std::vector<std::uint32_t>> m_buckets;
};

/// Random sequential insertion of equal spheres in the container, from the bottom up to the
/// height that gives `solid_fraction` over the whole container (0.3 is ~0.35 over the region the
/// centres can reach; random insertion jams near 0.38).
Particles insertColumn(const BedSpec& spec, double solid_fraction) {
    const double r = spec.radius;
    const double reach = spec.container_radius - r;
    const double volume = static_cast<double>(spec.count) * sphereVolume(r);
    const double height = volume / (solid_fraction * std::numbers::pi * spec.container_radius *
                                    spec.container_radius);
    std::mt19937_64 rng(spec.seed);
    std::uniform_real_distribution<double> across(-reach, reach);
    std::uniform_real_distribution<double> up(r, height);
    SphereBuckets buckets({-reach, -reach, 0.0}, {reach, reach, height + r}, 2.0 * r);
    Particles p;
    const double min_distance2 = 4.0 * r * r;
    std::size_t attempts = 0;
    while (p.size() < spec.count) {
        if (++attempts > 1000 * spec.count) {
            throw Error("bench bed: random insertion is stuck (solid fraction too high)");
        }
        const Vec3 x{across(rng), across(rng), up(rng)};
        if (x.x * x.x + x.y * x.y > reach * reach) {
            continue;
        }
        const bool overlaps = buckets.anyNear(
            x, [&](std::uint32_t k) { return norm2(p.position[k] - x) < min_distance2; });
        if (!overlaps) {
            buckets.insert(static_cast<std::uint32_t>(p.size()), x);
            p.add(x, r);
        }
    }
    return p;
}

double kineticEnergyPerParticle(const Particles& p) {
    return p.kineticEnergy() / static_cast<double>(p.size());
}

void stopAll(Particles& p) {
    std::fill(p.velocity.begin(), p.velocity.end(), Vec3{});
    std::fill(p.angular_velocity.begin(), p.angular_velocity.end(), Vec3{});
}

/// Runs the DEM on `p` with material `m` until the kinetic energy per particle is below
/// `threshold` (checked every 250 steps, after at least `min_steps`), at most `max_steps`.
/// With `quenched`, kinetic-energy damping: every 25 steps, once the kinetic energy has passed a
/// maximum, all particles are stopped. The bed then moves as a whole towards its equilibrium
/// (elastic energy turns into motion) and the motion is taken out at each peak: a stiffened bed
/// relaxes in a few elastic wave transits instead of bouncing. (Stopping each particle that moves
/// against its own force instead freezes the collective expansion: tried, the overlaps stayed.)
std::uint64_t relax(Particles& p, Walls& walls, const Material& m, double threshold,
                    std::uint64_t min_steps, std::uint64_t max_steps, bool quenched) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Material> materials{m};
    DemSettings settings;
    settings.dt = 0.2 * rayleighTime(m, p.radius.front());
    DemSolver solver(p, walls, materials, settings);
    double last_energy = 0.0;
    while (solver.stepCount() < max_steps) {
        for (int s = 0; s < 10; ++s) {
            solver.run(25);
            if (quenched) {
                const double energy = p.kineticEnergy();
                if (energy < last_energy) {
                    stopAll(p);
                    last_energy = 0.0;
                } else {
                    last_energy = energy;
                }
            }
        }
        if (solver.stepCount() >= min_steps && kineticEnergyPerParticle(p) < threshold) {
            break;
        }
    }
    const double elastic = solver.elasticEnergy() / static_cast<double>(p.size());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr,
                 "  bed stage E = %.0e Pa: %llu steps of %.2e s, per particle KE %.2e J, "
                 "elastic %.2e J; %.1f s\n",
                 m.youngs_modulus, static_cast<unsigned long long>(solver.stepCount()), settings.dt,
                 kineticEnergyPerParticle(p), elastic, seconds);
    return solver.stepCount();
}

std::string specLine(const BedSpec& spec) {
    return fmt::format("# tdem bench bed: count={} radius={:.17g} container_radius={:.17g} "
                       "youngs_modulus={:.17g} seed={}",
                       spec.count, spec.radius, spec.container_radius, spec.youngs_modulus,
                       spec.seed);
}

} // namespace

Material glass(double youngs_modulus) {
    Material m;
    m.youngs_modulus = youngs_modulus;
    return m;
}

Bed makeDenseBed(const BedSpec& spec) {
    const auto start = std::chrono::steady_clock::now();
    // One thread: the result is the same on any count, and on a shared 2-core machine a second
    // thread mostly spins at the barriers of the many short parallel regions per step.
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    Bed bed;
    bed.particles = insertColumn(spec, 0.3);
    bed.walls = cylinderContainer(spec.container_radius, std::nullopt);
    Particles& p = bed.particles;

    // Kinetic energy scale: lifting a particle by a tenth of its radius (m g R / 10); relaxed
    // means a thousandth of that (rms speed ~ 1 mm/s for the paper's beads).
    const double weight = glass(spec.youngs_modulus).density * sphereVolume(spec.radius) * 9.81;
    const double threshold = 1e-4 * weight * spec.radius;

    // Settle soft. The top layer falls ~half the column height: give it that time at least.
    Material soft = glass(std::min(5.0e6, spec.youngs_modulus));
    soft.restitution = 0.5;
    const double column = p.position.back().z;
    const double fall_time = std::sqrt(column / 9.81);
    const auto fall_steps =
        static_cast<std::uint64_t>(fall_time / (0.2 * rayleighTime(soft, spec.radius)));
    bed.stats.steps += relax(p, bed.walls, soft, threshold, fall_steps, 2 * fall_steps, false);
    bed.stats.steps += relax(p, bed.walls, soft, 1e-2 * threshold, 250, 1500, true);

    // Stiffen in x10 stages. Each shrinks the equilibrium overlaps by 10^(2/3) ~ 4.6 and releases
    // ~10x the stored elastic energy; kinetic-energy damping takes it out while the column expands
    // to its new equilibrium. That takes about one period of the column's slowest (compression)
    // mode, ~900 steps at 5e6 Pa, growing as E^(1/6) in steps (period ~ E^(-1/3), dt ~ E^(-1/2)):
    // each stage gets two.
    for (double e = 10.0 * soft.youngs_modulus; e <= spec.youngs_modulus * (1.0 + 1e-12);
         e *= 10.0) {
        Material stage = soft;
        stage.youngs_modulus = e;
        const auto steps =
            static_cast<std::uint64_t>(1800.0 * std::pow(e / soft.youngs_modulus, 1.0 / 6.0));
        bed.stats.steps += relax(p, bed.walls, stage, 0.0, steps, steps, true);
    }
    // Stopping all particles also stops the few that are still falling into contact (gaps of a
    // few overlaps); let them land with the real damping before the bed is frozen.
    Material last = soft;
    last.youngs_modulus = spec.youngs_modulus;
    bed.stats.steps += relax(p, bed.walls, last, 0.0, 6000, 6000, false);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.velocity[i] = {};
        p.angular_velocity[i] = {};
        p.force[i] = {};
        p.torque[i] = {};
    }
    bed.materials = {glass(spec.youngs_modulus)};
    p.setDerived(bed.materials);
    omp_set_num_threads(threads);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::uint64_t steps = bed.stats.steps;
    bed.stats = measureBed(spec, p);
    bed.stats.seconds = seconds;
    bed.stats.steps = steps;
    return bed;
}

BedStats measureBed(const BedSpec& spec, const Particles& p) {
    BedStats stats;
    const Walls walls = cylinderContainer(spec.container_radius, std::nullopt);
    PairContacts pairs;
    WallContacts wall_contacts;
    findContacts(p, walls, pairs, wall_contacts);
    const auto n = static_cast<double>(p.size());
    stats.contacts_per_particle = 2.0 * static_cast<double>(pairs.size()) / n;
    stats.wall_contacts_per_particle = static_cast<double>(wall_contacts.size()) / n;
    stats.kinetic_energy = kineticEnergyPerParticle(p);
    for (std::size_t i = 0; i < p.size(); ++i) {
        stats.height = std::max(stats.height, p.position[i].z + p.radius[i]);
    }

    const double r = spec.radius;
    const double inner = spec.container_radius - 2.0 * r;
    const double z_lo = 2.0 * r;
    const double z_hi = stats.height - 2.0 * r;
    SphereBuckets buckets({-spec.container_radius, -spec.container_radius, 0.0},
                          {spec.container_radius, spec.container_radius, stats.height}, 2.0 * r);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        buckets.insert(i, p.position[i]);
    }
    const double h = 0.25 * r;
    std::size_t inside = 0;
    std::size_t total = 0;
    for (double z = z_lo + 0.5 * h; z < z_hi; z += h) {
        for (double y = -inner + 0.5 * h; y < inner; y += h) {
            for (double x = -inner + 0.5 * h; x < inner; x += h) {
                if (x * x + y * y >= inner * inner) {
                    continue;
                }
                const Vec3 point{x, y, z};
                ++total;
                inside += buckets.anyNear(point,
                                          [&](std::uint32_t k) {
                                              return norm2(p.position[k] - point) <
                                                     p.radius[k] * p.radius[k];
                                          })
                              ? 1
                              : 0;
            }
        }
    }
    stats.solid_fraction =
        total > 0 ? static_cast<double>(inside) / static_cast<double>(total) : 0.0;
    return stats;
}

Bed loadOrMakeDenseBed(const BedSpec& spec, const std::string& cache_path) {
    std::ifstream in(cache_path);
    std::string line;
    if (in && std::getline(in, line) && line == specLine(spec)) {
        Bed bed;
        bed.walls = cylinderContainer(spec.container_radius, std::nullopt);
        bed.materials = {glass(spec.youngs_modulus)};
        std::getline(in, line); // how it was made
        std::istringstream made(line);
        std::string word;
        BedStats making;
        made >> word >> word >> making.steps >> word >> making.seconds; // # steps N seconds S
        std::getline(in, line);                                         // column names
        while (std::getline(in, line)) {
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream fields(line);
            Vec3 x;
            Vec3 v;
            Vec3 w;
            double radius = 0.0;
            if (fields >> x.x >> x.y >> x.z >> v.x >> v.y >> v.z >> w.x >> w.y >> w.z >> radius) {
                const std::size_t i = bed.particles.add(x, radius);
                bed.particles.velocity[i] = v;
                bed.particles.angular_velocity[i] = w;
            }
        }
        if (bed.particles.size() == spec.count) {
            bed.particles.setDerived(bed.materials);
            bed.stats = measureBed(spec, bed.particles);
            bed.stats.steps = making.steps;
            bed.stats.seconds = making.seconds;
            return bed;
        }
    }
    Bed bed = makeDenseBed(spec);
    std::ofstream out(cache_path);
    out << specLine(spec) << '\n'
        << fmt::format("# steps {} seconds {:.3f}\n", bed.stats.steps, bed.stats.seconds)
        << "x,y,z,vx,vy,vz,wx,wy,wz,radius\n";
    const Particles& p = bed.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        out << fmt::format(
            "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
            "{:.17g}\n",
            p.position[i].x, p.position[i].y, p.position[i].z, p.velocity[i].x, p.velocity[i].y,
            p.velocity[i].z, p.angular_velocity[i].x, p.angular_velocity[i].y,
            p.angular_velocity[i].z, p.radius[i]);
    }
    return bed;
}

} // namespace tdem::bench
