#pragma once
// The viscosity model a scene chose, one of a closed set; picked once per pass by std::visit.
#include <variant>

#include "impulse/fluid/artificial_viscosity.hpp"

namespace impulse::fluid {

enum class ViscosityModel { artificial };

using AnyViscosity = std::variant<ArtificialViscosity>;

}  // namespace impulse::fluid
