#include "tdem/workflow/Compress.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <numbers>

namespace tdem {

double travelToPressure(std::span<const PlateSample> curve, double first_contact_z, double target) {
    constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
    if (curve.empty()) {
        return kUnknown;
    }
    const PlateSample& last = curve.back();
    const double h = first_contact_z - last.plate_z;
    if (!(last.pressure > 0.0) || !(h > 0.0)) {
        return kUnknown;
    }
    // The latest row at half the pressure or less: the exponent over a doubling, which the
    // rattling of single spheres at low load cannot fake as easily as over one row.
    for (auto row = curve.rbegin() + 1; row != curve.rend(); ++row) {
        const double h_row = first_contact_z - row->plate_z;
        if (row->pressure > 0.5 * last.pressure) {
            continue;
        }
        if (!(row->pressure > 0.0) || !(h_row > 0.0) || !(h > h_row)) {
            return kUnknown;
        }
        const double exponent = std::log(last.pressure / row->pressure) / std::log(h / h_row);
        return h * std::pow(target / last.pressure, 1.0 / exponent);
    }
    return kUnknown;
}

Progress::Milestone estimateCompress(const CompressSettings& settings, const CompressResult& so_far,
                                     double plate_z, double bed_top, double dt) {
    Progress::Milestone estimate;
    const std::size_t next = so_far.targets.size();
    const std::size_t count = settings.target_pressures.size();
    if (next >= count) {
        estimate.name = "done";
        estimate.fraction = 1.0;
        estimate.steps_left = 0.0;
        return estimate;
    }
    const double target = settings.target_pressures[next];
    const double slow = settings.plate_speed * dt;
    if (!so_far.touched) {
        const double gap = std::max(0.0, plate_z - bed_top);
        const double fast = std::max(settings.approach_speed, settings.plate_speed) * dt;
        const double margin = std::min(gap, settings.approach_margin);
        estimate.name = "first contact";
        estimate.steps_left = (gap - margin) / fast + margin / slow;
        return estimate;
    }
    estimate.name = fmt::format("{:g} bar ({}/{})", target / 1e5, next + 1, count);
    const double needed =
        travelToPressure(so_far.plate_curve, so_far.first_contact_plate_z, target);
    const double done = so_far.first_contact_plate_z - plate_z;
    if (std::isfinite(needed) && needed > 0.0 && done >= 0.0) {
        estimate.fraction = std::clamp(done / needed, 0.0, 1.0);
        estimate.steps_left = std::max(0.0, needed - done) / slow;
    }
    return estimate;
}

namespace {

/// The highest sphere top [m], over every rank of a distributed run (a maximum rounds nothing).
double bedTop(DemSolver& solver) {
    const Particles& particles = solver.particles();
    double top = 0.0;
    for (std::size_t i = 0; i < particles.localCount(); ++i) {
        top = std::max(top, particles.position[i].z + particles.radius[i]);
    }
    return solver.maxOverRanks(top);
}

/// The plate's speed before its first contact [m/s]; refuses one that could cross the margin
/// in a few steps (the slowing down is decided once a step).
double checkedApproachSpeed(const CompressSettings& settings, double dt) {
    const double speed = std::max(settings.approach_speed, settings.plate_speed);
    if (speed > settings.plate_speed && !(speed * dt < 0.1 * settings.approach_margin)) {
        throw Error(fmt::format("compress: the approach ({:.4g} m/s) moves the plate {:.3g} m a "
                                "step, not under a tenth of the margin it slows down in "
                                "({:.3g} m): lower compress.approach_speed",
                                speed, speed * dt, settings.approach_margin));
    }
    return speed;
}

} // namespace

CompressResult compress(DemSolver& solver, const CompressSettings& settings, Progress& progress,
                        const std::function<void(const TargetReached&)>& on_target,
                        const CompressSafePoint& at_safe_point,
                        std::optional<CompressResult> resume) {
    Walls& walls = solver.walls();
    const auto plate_index = walls.find("plate");
    if (!plate_index) {
        throw Error("compress: the container has no plate (a cylinder container is needed)");
    }
    auto* plate = std::get_if<PlaneWall>(&walls.walls[*plate_index].shape);
    const Particles& particles = solver.particles();
    // A rank of a distributed run may hold no particle: count and radius over every rank.
    const double some = solver.maxOverRanks(particles.localCount() > 0 ? 1.0 : 0.0);
    if (some == 0.0 || settings.target_pressures.empty()) {
        throw Error("compress: there are no particles or no target pressures");
    }
    double smallest_radius = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles.localCount(); ++i) {
        smallest_radius = std::min(smallest_radius, particles.radius[i]);
    }
    smallest_radius = -solver.maxOverRanks(-smallest_radius);
    const double approach_speed = checkedApproachSpeed(settings, solver.dt());
    if (!resume) {
        plate->point.z = bedTop(solver) + settings.start_gap;
        plate->velocity = {0.0, 0.0, -settings.plate_speed};
        solver.refresh();
    }

    const double area = std::numbers::pi * settings.container_radius * settings.container_radius;
    auto sample = [&] {
        const double force = walls.walls[*plate_index].force.z;
        return PlateSample{solver.time(), plate->point.z, force, force / area};
    };
    CompressResult result;
    if (resume) {
        result = std::move(*resume);
    } else {
        result.start_time = solver.time();
    }
    std::size_t next = result.targets.size();
    const std::size_t n_targets = settings.target_pressures.size();
    const auto safe_point = [&](bool target_saved) {
        if (at_safe_point) {
            at_safe_point(result, target_saved);
        }
    };
    progress.start("compress", 0.0);
    while (next < n_targets) {
        // Until the plate first touches, it runs fast while the highest sphere is more than the
        // margin below it (a sphere still settling can open the gap again), else at
        // plate_speed: so every contact starts with the plate at plate_speed, as without it.
        if (!result.touched && approach_speed > settings.plate_speed) {
            const bool far = plate->point.z - bedTop(solver) > settings.approach_margin;
            plate->velocity = {0.0, 0.0, -(far ? approach_speed : settings.plate_speed)};
        }
        solver.step();
        const PlateSample now = sample();
        if (!result.touched && now.force > 0.0) {
            result.touched = true;
            result.first_contact_plate_z = now.plate_z;
        }
        const bool record = (solver.stepCount() % settings.record_interval) == 0;
        if (record) {
            result.plate_curve.push_back(now);
            progress.update(
                now.time, solver.stepCount(),
                estimateCompress(settings, result, now.plate_z, bedTop(solver), solver.dt()));
        }
        if (now.pressure >= settings.target_pressures[next]) {
            if (settings.relax_time > 0.0) {
                const Vec3 velocity = plate->velocity;
                plate->velocity = {};
                solver.run(
                    static_cast<std::uint64_t>(std::ceil(settings.relax_time / solver.dt())));
                plate->velocity = velocity;
                if (settings.held_targets &&
                    sample().pressure < 0.5 * settings.target_pressures[next]) {
                    continue;
                }
            }
            const PlateSample saved = sample();
            result.plate_curve.push_back(saved);
            const TargetReached reached{next, settings.target_pressures[next], saved,
                                        result.first_contact_plate_z - saved.plate_z};
            result.targets.push_back(reached);
            on_target(reached);
            ++next;
            safe_point(true);
            continue;
        }
        if (now.plate_z < 2.0 * smallest_radius) {
            throw Error(fmt::format("compress: the plate reached z = {:.4g} m without reaching "
                                    "{:.4g} Pa (last {:.4g} Pa): is the bed too small?",
                                    now.plate_z, settings.target_pressures[next], now.pressure));
        }
        if (settings.max_time > 0.0 && now.time - result.start_time > settings.max_time) {
            throw Error(fmt::format("compress: {:.4g} s passed without reaching {:.4g} Pa "
                                    "(last {:.4g} Pa); raise compress.max_time or plate_speed",
                                    settings.max_time, settings.target_pressures[next],
                                    now.pressure));
        }
        if (record) {
            safe_point(false);
        }
    }
    plate->velocity = {};
    progress.finish(fmt::format("{} targets", n_targets));
    return result;
}

} // namespace tdem
