#include "tdem/thermal/ContactRadius.hpp"

#include <fmt/format.h>

namespace tdem {

ContactRadiusModel parseContactRadiusModel(std::string_view name, const ErrorContext& context) {
    if (name == "geometric") {
        return ContactRadiusModel::geometric;
    }
    if (name == "hertz") {
        return ContactRadiusModel::hertz;
    }
    throw Error(context, fmt::format("unknown contact radius model \"{}\"; valid names: {}", name,
                                     fmt::join(contact_radius_names, ", ")));
}

std::string_view contactRadiusModelName(ContactRadiusModel model) noexcept {
    return model == ContactRadiusModel::geometric ? contact_radius_names[0]
                                                  : contact_radius_names[1];
}

} // namespace tdem
