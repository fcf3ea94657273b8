#include "tdem/analysis/PowerLawFit.hpp"

#include "tdem/core/Error.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace tdem {
namespace {

struct Data {
    std::vector<double> log_p;
    std::span<const double> y;

    double residualSumSquares(const Eigen::Vector3d& q) const {
        double sum = 0.0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double r = y[i] - (q[0] * std::exp(q[1] * log_p[i]) + q[2]);
            sum += r * r;
        }
        return sum;
    }
};

/// Best a, c for a fixed exponent b (linear least squares on u = p^b); false when u is constant.
bool linearFor(const Data& data, double b, Eigen::Vector3d& q) {
    const auto n = static_cast<double>(data.y.size());
    double mean_u = 0.0;
    double mean_y = 0.0;
    for (std::size_t i = 0; i < data.y.size(); ++i) {
        mean_u += std::exp(b * data.log_p[i]);
        mean_y += data.y[i];
    }
    mean_u /= n;
    mean_y /= n;
    double suu = 0.0;
    double suy = 0.0;
    for (std::size_t i = 0; i < data.y.size(); ++i) {
        const double du = std::exp(b * data.log_p[i]) - mean_u;
        suu += du * du;
        suy += du * (data.y[i] - mean_y);
    }
    // Relative test: the mean of equal values can differ from them by round-off.
    if (!(suu > 1e-20 * n * mean_u * mean_u)) {
        return false;
    }
    q = {suy / suu, b, mean_y - suy / suu * mean_u};
    return true;
}

} // namespace

double PowerLawFit::operator()(double p) const noexcept {
    return a * std::pow(p, b) + c;
}

PowerLawFit fitPowerLaw(std::span<const double> p, std::span<const double> y) {
    if (p.size() != y.size() || p.size() < 3) {
        throw Error("fitPowerLaw needs at least 3 (p, y) points (got " + std::to_string(p.size()) +
                    " p, " + std::to_string(y.size()) + " y)");
    }
    Data data{{}, y};
    for (const double value : p) {
        if (!(value > 0.0)) {
            throw Error("fitPowerLaw: pressures must be > 0 (got " + std::to_string(value) + ")");
        }
        data.log_p.push_back(std::log(value));
    }

    // Start: the exponent on a 0.01 grid over [-3, 3] with its best linear a, c. b = 0 is skipped:
    // there p^b is constant and a, c are not separable.
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    double best = std::numeric_limits<double>::infinity();
    for (int k = -300; k <= 300; ++k) {
        Eigen::Vector3d trial;
        if (k != 0 && linearFor(data, 0.01 * k, trial)) {
            const double value = data.residualSumSquares(trial);
            if (value < best) {
                best = value;
                q = trial;
            }
        }
    }
    if (!std::isfinite(best)) {
        throw Error("fitPowerLaw: all pressures are equal; a p^b + c cannot be fitted");
    }

    PowerLawFit fit;
    double value = best;
    double lambda = 1e-3;
    for (fit.iterations = 0; fit.iterations < 500; ++fit.iterations) {
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double power = std::exp(q[1] * data.log_p[i]);
            const Eigen::Vector3d row(power, q[0] * power * data.log_p[i], 1.0);
            normal += row * row.transpose();
            gradient += row * (y[i] - (q[0] * power + q[2]));
        }
        const double scale = normal.diagonal().maxCoeff();
        if (value == 0.0 || gradient.cwiseAbs().maxCoeff() <= 1e-30 * scale) {
            fit.converged = true;
            break;
        }
        bool improved = false;
        while (lambda < 1e20) {
            Eigen::Matrix3d damped = normal;
            damped.diagonal() *= 1.0 + lambda;
            const Eigen::Vector3d step = damped.ldlt().solve(gradient);
            const Eigen::Vector3d trial = q + step;
            const double trial_value = data.residualSumSquares(trial);
            if (trial_value < value) {
                const bool small =
                    (step.cwiseAbs().array() <= 1e-14 * (q.cwiseAbs().array() + 1e-300)).all();
                q = trial;
                value = trial_value;
                lambda = std::max(lambda / 10.0, 1e-15);
                improved = true;
                fit.converged = small;
                break;
            }
            lambda *= 10.0;
        }
        // No descent even with a tiny step: at the minimum to round-off.
        if (!improved || fit.converged) {
            fit.converged = true;
            break;
        }
    }
    fit.a = q[0];
    fit.b = q[1];
    fit.c = q[2];
    fit.residual_sum_squares = value;
    fit.rms_residual = std::sqrt(value / static_cast<double>(y.size()));
    return fit;
}

} // namespace tdem
