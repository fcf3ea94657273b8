#include "tdem/solver/HeatBalance.hpp"

namespace tdem {

double storedHeat(const Particles& particles) noexcept {
    double sum = 0.0;
    for (std::size_t p = 0; p < particles.localCount(); ++p) {
        sum += particles.heatCapacityOf(p) * particles.temperature[p];
    }
    return sum;
}

} // namespace tdem
