#pragma once
// The viscosity model a scene chose, one of a closed set; picked once per pass by std::visit.
#include <variant>

#include "impulse/fluid/artificial_viscosity.hpp"
#include "impulse/fluid/laminar_viscosity.hpp"
#include "impulse/fluid/sps_turbulence.hpp"

namespace impulse::fluid {

enum class ViscosityModel { artificial, laminar, laminar_sps };

using AnyViscosity = std::variant<ArtificialViscosity, LaminarViscosity, LaminarSpsViscosity>;

}  // namespace impulse::fluid
