#include "impulse/step/methods.hpp"

namespace impulse {

namespace {

template <int Dim>
fluid::AnyViscosity make_viscosity(const Settings<Dim>& s) {
  const fluid::LaminarViscosity laminar{s.kinematic_viscosity};
  if (s.viscosity != fluid::ViscosityModel::artificial && s.laminar_form == fluid::LaminarForm::central) {
    const fluid::CentralViscosity central{s.kinematic_viscosity};
    if (s.viscosity == fluid::ViscosityModel::laminar) return central;
    return fluid::CentralSpsViscosity{central, s.sps};
  }
  if (s.viscosity != fluid::ViscosityModel::artificial && s.laminar_form == fluid::LaminarForm::stress) {
    fluid::SpsConstants sps = s.sps;
    if (s.viscosity == fluid::ViscosityModel::laminar) sps.smagorinsky = sps.blin = 0.0;
    return fluid::StressViscosity{s.kinematic_viscosity, sps};
  }
  switch (s.viscosity) {
    case fluid::ViscosityModel::laminar:
      return laminar;
    case fluid::ViscosityModel::laminar_sps:
      return fluid::LaminarSpsViscosity{laminar, s.sps};
    case fluid::ViscosityModel::artificial:
      break;
  }
  return fluid::ArtificialViscosity{s.artificial_alpha, s.smoothing_length()};
}

template <int Dim>
typename Methods<Dim>::Correction make_correction(const Settings<Dim>& s) {
  switch (s.correction) {
    case fluid::CorrectionMode::viscous:
      return fluid::CorrectViscous{};
    case fluid::CorrectionMode::all:
      return fluid::CorrectAll{};
    case fluid::CorrectionMode::none:
      break;
  }
  return fluid::NoCorrection{};
}

template <int Dim>
typename Methods<Dim>::Space make_space(const Settings<Dim>& s) {
  bool any = false;
  for (bool p : s.periodic) any = any || p;
  if (!any) return boundaries::OpenSpace<Dim>{};
  return boundaries::PeriodicSpace<Dim>{s.domain.min, s.domain.max - s.domain.min, s.periodic};
}

template <int Dim>
fluid::AnyDensityDiffusion make_diffusion(const Settings<Dim>& s) {
  using Diffusion = fluid::AnyDensityDiffusion;
  if (s.density_diffusion <= 0.0) return Diffusion(fluid::NoDensityDiffusion{});
  const double h = s.smoothing_length();
  const fluid::MolteniColagrossiDiffusion plain{s.density_diffusion * h * s.sound_speed};
  if (s.density_diffusion_form == DensityDiffusionForm::molteni_colagrossi) return Diffusion(plain);
  fluid::FourtakasDiffusion fourtakas{
      plain, s.reference_density, s.gamma / (s.sound_speed * s.sound_speed), 1.0 / s.gamma, {}};
  for (int d = 0; d < Dim; ++d) fourtakas.gravity[static_cast<std::size_t>(d)] = s.gravity[d];
  return Diffusion(fourtakas);
}

template <int Dim>
fluid::AnyDensityFilter make_density_filter(const Settings<Dim>& s) {
  if (s.density_filter == DensityFilterType::shepard) return fluid::ShepardFilter{s.density_filter_every};
  return fluid::NoDensityFilter{};
}

}  // namespace

template <int Dim>
Methods<Dim> make_methods(const Settings<Dim>& s) {
  return Methods<Dim>{s,
                      {s.reference_density, s.sound_speed, s.gamma, s.background_pressure},
                      s.smoothing_kernel(),
                      make_viscosity(s),
                      make_correction(s),
                      make_space(s),
                      make_diffusion(s),
                      make_density_filter(s)};
}

template Methods<2> make_methods(const Settings<2>&);
template Methods<3> make_methods(const Settings<3>&);

}  // namespace impulse
