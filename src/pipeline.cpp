// What a scene compiled into: the passes of its step, in order, each with the variant chosen once
// at load (kernel, viscosity, correction, space, density diffusion, integrator, filter). The
// passes a scene does not use are absent: no correction or stress pass without a model that
// needs it, no Bullet world without a coupled body, no vorticity unless output asks for it.
#include <sstream>
#include <string>
#include <variant>

#include "impulse/simulation.hpp"

namespace impulse {

namespace {

// The compiled alternative of a variant, by the name its type carries.
template <class Variant>
std::string name_of(const Variant& variant) {
  return std::visit([](const auto& alternative) -> std::string { return std::decay_t<decltype(alternative)>::name; },
                    variant);
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

template <int Dim>
typename Simulation<Dim>::RatePasses Simulation<Dim>::rate_passes() const {
  const bool corrected = !std::holds_alternative<fluid::NoCorrection>(correction_);
  const bool stress_models = std::holds_alternative<fluid::LaminarSpsViscosity>(viscosity_) ||
                             std::holds_alternative<fluid::StressViscosity>(viscosity_);
  const bool lo_shao = std::holds_alternative<fluid::LaminarViscosity>(viscosity_);
  return {.corrected = corrected,
          .matrices_first = corrected && !stress_models && !lo_shao,
          .viscous_stress = stress_models,
          .fused_lo_shao = corrected && lo_shao};
}

template <int Dim>
std::vector<PipelinePass> Simulation<Dim>::pipeline() const {
  const std::string kernel = name_of(kernel_);
  const RatePasses passes = rate_passes();
  std::vector<PipelinePass> out;
  out.push_back({pass::neighbours, "cell-sorted Verlet list (support + " + number(neighbours_.skin()) +
                                       " m skin), rebuilt when a particle may have moved half the skin"});
  // Kick-drift-kick: the continuity sweep at the half step comes before the momentum sweep.
  const bool kick_drift_kick = std::holds_alternative<integrators::KickDriftKick>(integrator_);
  if (kick_drift_kick) out.push_back({pass::continuity, kernel + ", " + name_of(diffusion_) + ", at the half step"});
  out.push_back({pass::equation_of_state, "Tait, gamma = " + number(eos_.gamma)});
  if (settings_.boundary_pressure == boundaries::BoundaryPressure::extrapolated)
    out.push_back({pass::boundary_pressure, std::string("extrapolated from the fluid (Adami et al. 2012)") +
                                                (bodies_.empty() ? "" : ", with the bodies' accelerations")});
  if (settings_.mirrored_wall_velocity) out.push_back({pass::wall_velocity, "mirrored through the walls"});
  if (passes.matrices_first) out.push_back({pass::correction_matrices, kernel});
  if (passes.viscous_stress)
    out.push_back({passes.corrected ? pass::corrected_viscous_stress : pass::viscous_stress,
                   kernel + ", velocity gradient " + (passes.corrected ? "with L_a" : "uncorrected") + ", " +
                       name_of(viscosity_)});
  out.push_back({passes.fused_lo_shao ? pass::corrected_rates : pass::rates,
                 kernel + ", " + name_of(viscosity_) + ", " + name_of(correction_) + ", " + name_of(space_) + ", " +
                     name_of(diffusion_)});
  if (settings_.body_force[0]) out.push_back({pass::body_force, "formulas of x, y"});
  std::size_t coupled = 0;
  for (const auto& body : bodies_) coupled += body.coupled() ? 1 : 0;
  out.push_back({pass::integration,
                 name_of(integrator_) + (kick_drift_kick ? " (one momentum and one continuity sweep a step)"
                                         : std::holds_alternative<integrators::Verlet<Dim>>(integrator_)
                                             ? " (one rate evaluation a step)"
                                             : " (two rate evaluations a step)")});
  if (!bodies_.empty())
    out.push_back({pass::bodies, std::to_string(bodies_.size() - coupled) + " prescribed, " + std::to_string(coupled) +
                                     " coupled" + (bullet_ ? " (one Bullet world)" : " (no Bullet world)")});
  std::string filter = name_of(density_filter_);
  if (const auto* shepard = std::get_if<fluid::ShepardFilter>(&density_filter_))
    filter += " every " + std::to_string(shepard->every) + " steps";
  out.push_back({pass::density_filter, filter});
  if (settings_.particle_shifting > 0.0)
    out.push_back({pass::particle_shifting, "coefficient " + number(settings_.particle_shifting)});
  out.push_back({pass::removal, "fluid particles that left the domain"});
  return out;
}

template std::vector<PipelinePass> Simulation<2>::pipeline() const;
template Simulation<2>::RatePasses Simulation<2>::rate_passes() const;

}  // namespace impulse
