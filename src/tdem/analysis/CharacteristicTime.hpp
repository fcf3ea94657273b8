#pragma once

#include <span>

namespace tdem {

/// Eq. (41) on a sampled history of one section (the mid-height bin):
/// tau = int_0^inf (T_steady - T) dt / (T_steady - T_init).
struct CharacteristicTime {
    double tau = 0.0; ///< [s]
    double tail_fraction =
        0.0; ///< share of tau that is the extrapolated tail beyond the last sample
};

/// `times` ascending, `temperatures` the section temperature at each. A history that starts after
/// t = 0 is preceded by (0, T_init). The integral uses the trapezoidal rule up to the last sample
/// and, when the last two deviations T_steady - T have the same sign and shrink, adds the tail of
/// an exponential through them, d_last / k with k = ln(d_prev / d_last) / (t_last - t_prev) (the
/// slowest Fourier mode dominates late times), provided its decay time 1/k is shorter than the
/// record t_last (a slower "decay" is a plateau: T_steady slightly off, or noise); otherwise no
/// tail. T_steady should be the steady value of the same section (the steady solve binned alike),
/// else the plateau offset integrates into tau. Throws tdem::Error on fewer than
/// two samples, unsorted times, mismatched sizes or T_steady == T_init.
CharacteristicTime characteristicTime(std::span<const double> times,
                                      std::span<const double> temperatures,
                                      double steady_temperature, double initial_temperature);

} // namespace tdem
