#include "tdem/workflow/Compress.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <numbers>

namespace tdem {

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
    if (particles.empty() || settings.target_pressures.empty()) {
        throw Error("compress: there are no particles or no target pressures");
    }
    double top = 0.0;
    double smallest_radius = particles.radius[0];
    for (std::size_t i = 0; i < particles.localCount(); ++i) {
        top = std::max(top, particles.position[i].z + particles.radius[i]);
        smallest_radius = std::min(smallest_radius, particles.radius[i]);
    }
    if (!resume) {
        plate->point.z = top + settings.start_gap;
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
        solver.step();
        const PlateSample now = sample();
        if (!result.touched && now.force > 0.0) {
            result.touched = true;
            result.first_contact_plate_z = now.plate_z;
        }
        const bool record = (solver.stepCount() % settings.record_interval) == 0;
        if (record) {
            result.plate_curve.push_back(now);
            const double target = settings.target_pressures[next];
            // Plate travel grows like p^(2/3) in a Hertzian bed: a fairer progress measure.
            const double part = std::pow(std::clamp(now.pressure / target, 0.0, 1.0), 2.0 / 3.0);
            progress.update(now.time, solver.stepCount(),
                            (static_cast<double>(next) + part) / static_cast<double>(n_targets));
        }
        if (now.pressure >= settings.target_pressures[next]) {
            if (settings.relax_time > 0.0) {
                const Vec3 velocity = plate->velocity;
                plate->velocity = {};
                solver.run(
                    static_cast<std::uint64_t>(std::ceil(settings.relax_time / solver.dt())));
                plate->velocity = velocity;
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
