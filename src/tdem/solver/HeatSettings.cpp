#include "tdem/solver/HeatSettings.hpp"

#include <fmt/format.h>

namespace tdem {

HeatMethod parseHeatMethod(std::string_view name, const ErrorContext& context) {
    if (name == "explicit") {
        return HeatMethod::explicit_euler;
    }
    if (name == "implicit" || name == "backward-euler") {
        return HeatMethod::backward_euler;
    }
    if (name == "crank-nicolson") {
        return HeatMethod::crank_nicolson;
    }
    throw Error(context, fmt::format("unknown heat solver \"{}\"; valid names: {} (and \"steady\" "
                                     "for the steady-state network solve)",
                                     name, fmt::join(heat_method_names, ", ")));
}

std::string_view heatMethodName(HeatMethod method) noexcept {
    switch (method) {
    case HeatMethod::explicit_euler:
        return "explicit";
    case HeatMethod::backward_euler:
        return "backward-euler";
    case HeatMethod::crank_nicolson:
        return "crank-nicolson";
    }
    return "explicit";
}

} // namespace tdem
