#pragma once

#include "tdem/core/Error.hpp"
#include "tdem/thermal/ConductanceGraph.hpp"

#include <array>
#include <functional>
#include <string>
#include <string_view>

namespace tdem {

/// The time integrators of the particle energy equation C dT/dt = -K T + b (docs/models.md, "Energy
/// equation" and "Solvers").
///   explicit_euler:  forward Euler, rates at T^n; stable and monotone below
///                    explicitStableTimeStep() (first order).
///   backward_euler:  rates at T^{n+1}, one sparse SPD solve per step, any dt (first order).
///   crank_nicolson:  rates at (T^n + T^{n+1}) / 2, any dt (second order; oscillates for
///                    dt far above the bound, though it stays bounded).
enum class HeatMethod { explicit_euler, backward_euler, crank_nicolson };

/// Case-file names: "explicit", "implicit" (= backward Euler), "backward-euler",
/// "crank-nicolson". The steady solver is solveSteadyState(), not a time integrator.
inline constexpr std::array<std::string_view, 4> heat_method_names{
    "explicit", "implicit", "backward-euler", "crank-nicolson"};

HeatMethod parseHeatMethod(std::string_view name, const ErrorContext& context = {});
std::string_view heatMethodName(HeatMethod method) noexcept;

/// What the explicit stepper does with dt above the stability bound.
enum class StabilityPolicy {
    refuse, ///< throw tdem::Error with the bound and the requested dt
    warn,   ///< call HeatSettings::warn once per network and go on
};

/// Everything a heat stage needs to choose; io/ fills it from the case file.
struct HeatSettings {
    ConductanceSettings conductance;
    HeatMethod method = HeatMethod::explicit_euler;
    StabilityPolicy stability = StabilityPolicy::refuse;
    /// Receives warnings (stability); by default they go to stderr.
    std::function<void(const std::string&)> warn;
};

} // namespace tdem
