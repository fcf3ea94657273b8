#include "tdem/analysis/PowerLawFit.hpp"

#include "tdem/core/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace tdem {
namespace {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<Vector3, 3>;

/// Solves m x = rhs by Gaussian elimination with partial pivoting; false when m is singular to
/// round-off (the caller then damps more).
bool solve3(Matrix3 m, Vector3 rhs, Vector3& x) {
    double largest = 0.0;
    for (const Vector3& row : m) {
        for (const double value : row) {
            largest = std::max(largest, std::abs(value));
        }
    }
    for (int col = 0; col < 3; ++col) {
        int pivot = col;
        for (int row = col + 1; row < 3; ++row) {
            if (std::abs(m[row][col]) > std::abs(m[pivot][col])) {
                pivot = row;
            }
        }
        if (!(std::abs(m[pivot][col]) > 1e-300 + 1e-15 * largest)) {
            return false;
        }
        std::swap(m[col], m[pivot]);
        std::swap(rhs[col], rhs[pivot]);
        for (int row = col + 1; row < 3; ++row) {
            const double factor = m[row][col] / m[col][col];
            for (int k = col; k < 3; ++k) {
                m[row][k] -= factor * m[col][k];
            }
            rhs[row] -= factor * rhs[col];
        }
    }
    for (int row = 2; row >= 0; --row) {
        double sum = rhs[row];
        for (int k = row + 1; k < 3; ++k) {
            sum -= m[row][k] * x[k];
        }
        x[row] = sum / m[row][row];
    }
    return true;
}

struct Data {
    std::vector<double> log_p;
    std::span<const double> y;

    double residualSumSquares(const Vector3& q) const {
        double sum = 0.0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double r = y[i] - (q[0] * std::exp(q[1] * log_p[i]) + q[2]);
            sum += r * r;
        }
        return sum;
    }
};

/// Best a, c for a fixed exponent b (linear least squares on u = p^b); false when u is constant.
bool linearFor(const Data& data, double b, Vector3& q) {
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
    Vector3 q{};
    double best = std::numeric_limits<double>::infinity();
    for (int k = -300; k <= 300; ++k) {
        Vector3 trial{};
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
        Matrix3 normal{};
        Vector3 gradient{};
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double power = std::exp(q[1] * data.log_p[i]);
            const Vector3 row{power, q[0] * power * data.log_p[i], 1.0};
            const double residual = y[i] - (q[0] * power + q[2]);
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) {
                    normal[r][c] += row[r] * row[c];
                }
                gradient[r] += row[r] * residual;
            }
        }
        const double scale = std::max({normal[0][0], normal[1][1], normal[2][2]});
        const double steepest =
            std::max({std::abs(gradient[0]), std::abs(gradient[1]), std::abs(gradient[2])});
        if (value == 0.0 || steepest <= 1e-30 * scale) {
            fit.converged = true;
            break;
        }
        bool improved = false;
        while (lambda < 1e20) {
            Matrix3 damped = normal;
            for (int r = 0; r < 3; ++r) {
                damped[r][r] *= 1.0 + lambda;
            }
            Vector3 step{};
            if (!solve3(damped, gradient, step)) {
                lambda *= 10.0;
                continue;
            }
            const Vector3 trial{q[0] + step[0], q[1] + step[1], q[2] + step[2]};
            const double trial_value = data.residualSumSquares(trial);
            if (trial_value < value) {
                bool small = true;
                for (int r = 0; r < 3; ++r) {
                    small = small && std::abs(step[r]) <= 1e-14 * (std::abs(q[r]) + 1e-300);
                }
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
