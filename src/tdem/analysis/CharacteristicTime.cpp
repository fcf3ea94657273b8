#include "tdem/analysis/CharacteristicTime.hpp"

#include "tdem/core/Error.hpp"

#include <cmath>
#include <string>

namespace tdem {

CharacteristicTime characteristicTime(std::span<const double> times,
                                      std::span<const double> temperatures,
                                      double steady_temperature, double initial_temperature) {
    if (times.size() != temperatures.size() || times.size() < 2) {
        throw Error("characteristicTime needs at least two (time, temperature) samples (got " +
                    std::to_string(times.size()) + " times, " +
                    std::to_string(temperatures.size()) + " temperatures)");
    }
    const double span = steady_temperature - initial_temperature;
    if (span == 0.0) {
        throw Error("characteristicTime undefined: the steady temperature equals the initial one");
    }
    double integral = 0.0;
    double previous_time = 0.0;
    double previous_deviation = span;
    if (times[0] < 0.0) {
        throw Error("characteristicTime: times must be >= 0");
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (k > 0 && !(times[k] > times[k - 1])) {
            throw Error("characteristicTime: times must increase strictly (sample " +
                        std::to_string(k) + ")");
        }
        const double deviation = steady_temperature - temperatures[k];
        integral += 0.5 * (times[k] - previous_time) * (deviation + previous_deviation);
        previous_time = times[k];
        previous_deviation = deviation;
    }
    const std::size_t n = times.size();
    const double d_prev = steady_temperature - temperatures[n - 2];
    const double d_last = steady_temperature - temperatures[n - 1];
    double tail = 0.0;
    if (d_prev * d_last > 0.0 && std::abs(d_last) < std::abs(d_prev)) {
        const double rate = std::log(d_prev / d_last) / (times[n - 1] - times[n - 2]);
        // A decay slower than the whole record is a plateau (T_steady a little off, noise), not
        // a measured approach: extrapolating it would add an unbounded tail.
        if (rate * times[n - 1] > 1.0) {
            tail = d_last / rate;
        }
    }
    const double tau = (integral + tail) / span;
    return {tau, tau != 0.0 ? tail / span / tau : 0.0};
}

} // namespace tdem
