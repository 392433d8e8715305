#pragma once
// The viscosity model a scene chose, one of a closed set; picked once per pass by std::visit.
#include <variant>

#include "impulse/fluid/artificial_viscosity.hpp"
#include "impulse/fluid/central_viscosity.hpp"
#include "impulse/fluid/laminar_viscosity.hpp"
#include "impulse/fluid/sps_turbulence.hpp"

namespace impulse::fluid {

enum class ViscosityModel { artificial, laminar, laminar_sps };
// How the laminar term is discretised: Lo & Shao (2002), the paper's eq. (11); as the
// divergence of 2 rho nu0 S from the (corrected) velocity gradient; or as a central pair force.
enum class LaminarForm { lo_shao, stress, central };

using AnyViscosity = std::variant<ArtificialViscosity, LaminarViscosity, LaminarSpsViscosity, StressViscosity,
                                  CentralViscosity, CentralSpsViscosity>;

}  // namespace impulse::fluid
