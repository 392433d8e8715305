#pragma once
// The scene's options as the closed sets of value types the passes are compiled for: each is
// picked once per pass by std::visit, never per pair.
#include <variant>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/density_diffusion.hpp"
#include "impulse/fluid/density_filter.hpp"
#include "impulse/fluid/eos_tait.hpp"
#include "impulse/fluid/viscosity.hpp"
#include "impulse/kernels.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse {

template <int Dim>
struct Methods {
  using Correction = fluid::AnyCorrection;
  using Space = boundaries::AnySpace<Dim>;

  const Settings<Dim>& settings;
  fluid::TaitEquationOfState eos;
  AnyKernel<Dim> kernel;
  fluid::AnyViscosity viscosity;
  Correction correction;
  Space space;
  fluid::AnyDensityDiffusion diffusion;
  fluid::AnyDensityFilter density_filter;

  bool corrected() const { return !std::holds_alternative<fluid::NoCorrection>(correction); }
  const boundaries::PeriodicSpace<Dim>* periodic() const { return std::get_if<boundaries::PeriodicSpace<Dim>>(&space); }
};

template <int Dim>
Methods<Dim> make_methods(const Settings<Dim>& settings);

}  // namespace impulse
