// The rate evaluation: equation of state, then what the pair pass needs beyond the particle
// state (only what the scene's options use), then the pair pass the scene compiled, then the
// forces that are not pair forces and the fluid's load on the bodies.
#include <type_traits>

#include "impulse/fluid/lo_shao_corrected.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/vector_gradients.hpp"
#include "impulse/fluid/vector_rates.hpp"
#include "impulse/fluid/velocity_gradient.hpp"
#include "impulse/step/passes.hpp"
#include "impulse/step/variant_name.hpp"

namespace impulse::passes {

namespace {

// Which passes run before and as the pair pass.
struct RatePasses {
  bool corrected;          // a Bonet-Lok correction is on
  bool matrices_first;     // L_a in a pass of its own (artificial viscosity, every gradient corrected)
  bool viscous_stress;     // velocity gradient and tau/rho before the pair pass (SPS, stress form)
  bool fused_lo_shao;      // the corrected Lo & Shao term sums L_a inside the pair pass
  bool eddy_viscosity;     // velocity gradient, nu_t and k before the pair pass (central form + SPS)
  bool isotropic_weights;  // the central form's pair weights before the pair pass
};

template <int Dim>
RatePasses rate_passes(const Methods<Dim>& m) {
  const bool stress_models = std::holds_alternative<fluid::LaminarSpsViscosity>(m.viscosity) ||
                             std::holds_alternative<fluid::StressViscosity>(m.viscosity);
  const bool lo_shao = std::holds_alternative<fluid::LaminarViscosity>(m.viscosity);
  return {.corrected = m.corrected(),
          .matrices_first = m.corrected() && !stress_models && !lo_shao,
          .viscous_stress = stress_models,
          .fused_lo_shao = m.corrected() && lo_shao,
          .eddy_viscosity = std::holds_alternative<fluid::CentralSpsViscosity>(m.viscosity),
          .isotropic_weights = m.settings.isotropic_weights};
}

// Whether the passes that run in double precision only take SIMD lanes: the velocity gradient,
// the Bonet-Lok matrices (fluid/vector_gradients.hpp) and the corrected Lo & Shao model's fused
// pass; wherever the pair passes may use lanes.
template <int Dim>
bool double_precision_lanes(const Methods<Dim>& m) {
  return m.settings.vector_pair_passes && fluid::vector::lanes() > 0;
}
template <int Dim>
fluid::vector::GradientArguments<Dim> gradient_arguments(const State<Dim>& s, const Methods<Dim>& m,
                                                         std::span<const Vec<Dim>> velocity) {
  const auto& p = s.particles;
  return {m.kernel, m.space, s.neighbours, p.position, velocity, p.mass, p.density, p.kind};
}

template <int Dim>
void correction_matrices(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  s.scratch.correction_matrices.resize(p.size());
  if (double_precision_lanes(m)) {
    s.correction_fallbacks = fluid::vector::bonet_lok_matrices(gradient_arguments<Dim>(s, m, p.velocity),
                                                               m.settings.correction_min_reciprocal_condition,
                                                               s.scratch.correction_matrices);
    return;
  }
  s.correction_fallbacks = std::visit(
      [&](const auto& kernel, const auto& space) {
        return fluid::bonet_lok_matrices<Dim>(kernel, space, s.neighbours, p.position, p.mass, p.density, p.kind,
                                              m.settings.correction_min_reciprocal_condition,
                                              s.scratch.correction_matrices);
      },
      m.kernel, m.space);
}

template <int Dim>
void viscous_stress(State<Dim>& s, const Methods<Dim>& m, std::span<const Vec<Dim>> viscous_velocity, bool corrected) {
  s.correction_fallbacks = velocity_gradient(s, m, viscous_velocity, corrected);
  auto& tau = s.scratch.viscous_stress;
  tau.resize(s.particles.size());
  if (const auto* sps = std::get_if<fluid::LaminarSpsViscosity>(&m.viscosity))
    fluid::viscous_stress<Dim>(0.0, sps->sps, s.particles.kind, s.scratch.velocity_gradient, tau);
  if (const auto* stress = std::get_if<fluid::StressViscosity>(&m.viscosity))
    fluid::viscous_stress<Dim>(stress->kinematic_viscosity, stress->sps, s.particles.kind, s.scratch.velocity_gradient,
                               tau);
}

template <int Dim>
void eddy_viscosity(State<Dim>& s, const Methods<Dim>& m, std::span<const Vec<Dim>> viscous_velocity) {
  velocity_gradient(s, m, viscous_velocity, false);
  auto& scratch = s.scratch;
  scratch.eddy_viscosity.resize(s.particles.size());
  scratch.sps_isotropic.resize(s.particles.size());
  fluid::eddy_viscosity<Dim>(std::get<fluid::CentralSpsViscosity>(m.viscosity).sps, s.particles.kind,
                             scratch.velocity_gradient, scratch.eddy_viscosity, scratch.sps_isotropic);
}

template <int Dim>
void isotropic_weights(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  s.scratch.isotropic_weights.resize(p.size());
  s.correction_fallbacks = std::visit(
      [&](const auto& kernel, const auto& space) {
        return fluid::isotropic_weights<Dim>(kernel, space, s.neighbours, p.position, p.mass, p.density, {},
                                             s.scratch.isotropic_weights);
      },
      m.kernel, m.space);
}

template <int Dim>
fluid::RatesInput<Dim> rates_input(const State<Dim>& s, std::span<const Vec<Dim>> viscous_velocity) {
  const auto& p = s.particles;
  fluid::RatesInput<Dim> in{p.position,    p.velocity, p.density, p.pressure,
                            p.sound_speed, p.mass,     p.kind,    viscous_velocity};
  in.correction = s.scratch.correction_matrices;
  in.sps_stress = s.scratch.viscous_stress;
  in.eddy_viscosity = s.scratch.eddy_viscosity;
  in.sps_isotropic = s.scratch.sps_isotropic;
  in.isotropic_weights = s.scratch.isotropic_weights;
  return in;
}

template <int Dim>
fluid::RatesOutput<Dim> rates_output(State<Dim>& s) {
  auto& p = s.particles;
  p.density_rate.resize(p.size());
  p.acceleration.resize(p.size());
  p.viscous_signal.resize(p.size());
  return {p.density_rate, p.acceleration, p.viscous_signal};
}

template <int Dim>
fluid::vector::Precision precision(const Methods<Dim>& m) {
  return m.settings.single_precision_pairs ? fluid::vector::Precision::single_precision
                                           : fluid::vector::Precision::double_precision;
}
template <int Dim>
bool vector_pair_pass(const Methods<Dim>& m) {
  return m.settings.vector_pair_passes && !m.settings.isotropic_weights &&
         fluid::vector::covers(m.viscosity, m.correction, precision(m));
}
template <int Dim>
bool vector_continuity(const Methods<Dim>& m) {
  return m.settings.vector_pair_passes && fluid::vector::lanes(precision(m)) > 0;
}

// How a pair pass runs, for `impulse check`.
std::string lanes_description(bool vector, fluid::vector::Precision precision) {
  if (!vector) return "scalar";
  const bool single = precision == fluid::vector::Precision::single_precision;
  return "SIMD " + fluid::vector::instruction_set() + ", " + std::to_string(fluid::vector::lanes(precision)) +
         " pairs a time" + (single ? ", single precision" : "");
}
template <int Dim>
fluid::vector::PairPassArguments<Dim> vector_arguments(const State<Dim>& s, const Methods<Dim>& m,
                                                       const fluid::RatesInput<Dim>& in) {
  return {m.kernel, m.viscosity, m.correction, m.space, m.diffusion, s.neighbours, in, precision(m)};
}

template <int Dim>
void pair_pass(State<Dim>& s, const Methods<Dim>& m, std::span<const Vec<Dim>> viscous_velocity) {
  const fluid::RatesOutput<Dim> out = rates_output(s);
  const fluid::RatesInput<Dim> in = rates_input(s, viscous_velocity);
  ++s.rate_evaluations;
  if (vector_pair_pass(m)) {
    fluid::vector::continuity_and_momentum(vector_arguments(s, m, in), m.settings.gravity, out);
    return;
  }
  std::visit(
      [&](const auto& kernel, const auto& viscosity, const auto& correction, const auto& space, const auto& diffusion) {
        using Viscosity = std::decay_t<decltype(viscosity)>;
        using Correction = std::decay_t<decltype(correction)>;
        if constexpr (fluid::generic_pair_pass<Viscosity, Correction>())
          fluid::continuity_and_momentum<Dim, Correction>(kernel, viscosity, space, s.neighbours, in,
                                                          m.settings.gravity, out, diffusion);
      },
      m.kernel, m.viscosity, m.correction, m.space, m.diffusion);
}

template <int Dim>
void fused_lo_shao_pass(State<Dim>& s, const Methods<Dim>& m, std::span<const Vec<Dim>> viscous_velocity) {
  s.scratch.correction_matrices.resize(s.particles.size());  // before the spans are taken
  const fluid::RatesOutput<Dim> out = rates_output(s);
  const fluid::RatesInput<Dim> in = rates_input(s, viscous_velocity);
  ++s.rate_evaluations;
  if (double_precision_lanes(m)) {
    s.correction_fallbacks = fluid::vector::lo_shao_corrected_rates(vector_arguments(s, m, in), m.settings.gravity,
                                                                    m.settings.correction_min_reciprocal_condition,
                                                                    s.scratch.correction_matrices, out);
    return;
  }
  const auto& lo_shao = std::get<fluid::LaminarViscosity>(m.viscosity);
  std::visit(
      [&](const auto& kernel, const auto& correction, const auto& space, const auto& diffusion) {
        using Correction = std::decay_t<decltype(correction)>;
        if constexpr (Correction::viscous)
          s.correction_fallbacks = fluid::lo_shao_corrected_rates<Dim, Correction>(
              kernel, lo_shao, space, s.neighbours, in, m.settings.gravity,
              m.settings.correction_min_reciprocal_condition, s.scratch.correction_matrices, out, diffusion);
      },
      m.kernel, m.correction, m.space, m.diffusion);
}

// Serial: a formula object holds its variables, so it is evaluated by one thread.
template <int Dim>
void add_body_force(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  auto& arguments = s.scratch.formula_arguments;
  arguments.resize(Dim);
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != Kind::fluid) continue;
    for (int d = 0; d < Dim; ++d) arguments[d] = p.position[a][d];
    for (int d = 0; d < Dim; ++d) p.acceleration[a][d] += m.settings.body_force[d]->evaluate(arguments);
  }
}

}  // namespace

template <int Dim>
std::vector<Stage> rate_evaluation(State<Dim>& s, const Methods<Dim>& m, const boundaries::WallCondition<Dim>& wall) {
  const std::string kernel = variant_name(m.kernel);
  const RatePasses passes = rate_passes(m);
  const auto wall_velocity = wall.viscous_velocity;
  std::vector<Stage> out;
  out.push_back({"equation of state", "Tait, gamma = " + number(m.eos.gamma), [&s, &m] {
                   auto& p = s.particles;
                   fluid::apply_equation_of_state(m.eos, p.density, p.pressure, p.sound_speed);
                 }});
  out.insert(out.end(), wall.before_rates.begin(), wall.before_rates.end());
  constexpr auto double_precision = fluid::vector::Precision::double_precision;
  const std::string sums_lanes = lanes_description(double_precision_lanes(m), double_precision);
  if (passes.matrices_first)
    out.push_back({"Bonet-Lok matrices", kernel + ", " + sums_lanes, [&s, &m] { correction_matrices(s, m); }});
  if (passes.viscous_stress)
    out.push_back(
        {passes.corrected ? "Bonet-Lok + viscous stress" : "viscous stress",
         kernel + ", velocity gradient " + (passes.corrected ? "with L_a" : "uncorrected") + ", " +
             variant_name(m.viscosity) + ", " + sums_lanes,
         [&s, &m, wall_velocity, corrected = passes.corrected] { viscous_stress(s, m, wall_velocity(), corrected); }});
  if (passes.eddy_viscosity)
    out.push_back({"eddy viscosity",
                   kernel + ", velocity gradient uncorrected, " + variant_name(m.viscosity) + ", " + sums_lanes,
                   [&s, &m, wall_velocity] { eddy_viscosity(s, m, wall_velocity()); }});
  if (passes.isotropic_weights)
    out.push_back({"isotropic weights",
                   kernel + ", pair weights of the central form (blended toward 1 at Shepard sums " +
                       number(fluid::IsotropicWeightLimits{}.cut_support) + "-" +
                       number(fluid::IsotropicWeightLimits{}.full_support) + ")",
                   [&s, &m] { isotropic_weights(s, m); }});
  const std::string pair = kernel + ", " + variant_name(m.viscosity) + (passes.isotropic_weights ? " weighted" : "") +
                           ", " + variant_name(m.correction) + ", " + variant_name(m.space) + ", " +
                           variant_name(m.diffusion) + ", " +
                           (passes.fused_lo_shao ? lanes_description(double_precision_lanes(m), double_precision)
                                                 : lanes_description(vector_pair_pass(m), precision(m)));
  if (passes.fused_lo_shao)
    out.push_back({"density rate + forces (with Bonet-Lok)", pair,
                   [&s, &m, wall_velocity] { fused_lo_shao_pass(s, m, wall_velocity()); }});
  else
    out.push_back({"density rate + forces", pair, [&s, &m, wall_velocity] { pair_pass(s, m, wall_velocity()); }});
  if (m.settings.body_force[0])
    out.push_back(
        {"body force", Dim == 2 ? "formulas of x, y" : "formulas of x, y, z", [&s, &m] { add_body_force(s, m); }});
  if (!s.bodies.empty())
    out.push_back({"loads on bodies", "pressure and viscous forces of the fluid on each body", [&s, &m] {
                     auto& p = s.particles;
                     bodies::sum_fluid_loads<Dim>(m.space, p.id, p.kind, p.position, p.mass, p.acceleration, s.bodies);
                   }});
  return out;
}

template <int Dim>
void continuity_sweep(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  p.density_rate.resize(p.size());
  const fluid::RatesInput<Dim> in{p.position,    p.velocity, p.density, p.pressure,
                                  p.sound_speed, p.mass,     p.kind,    p.velocity};
  if (vector_continuity(m)) {
    fluid::vector::continuity(vector_arguments(s, m, in), p.density_rate);
    return;
  }
  std::visit(
      [&](const auto& kernel, const auto& space, const auto& diffusion) {
        fluid::continuity<Dim>(kernel, space, s.neighbours, in, p.density_rate, diffusion);
      },
      m.kernel, m.space, m.diffusion);
}

template <int Dim>
std::string continuity_variant(const Methods<Dim>& m) {
  return variant_name(m.kernel) + ", " + variant_name(m.diffusion) + ", " +
         lanes_description(vector_continuity(m), precision(m));
}

template <int Dim>
std::int64_t velocity_gradient(State<Dim>& s, const Methods<Dim>& m, std::span<const Vec<Dim>> velocity,
                               bool corrected) {
  auto& p = s.particles;
  auto& gradient = s.scratch.velocity_gradient;
  gradient.resize(p.size());
  if (corrected) s.scratch.correction_matrices.resize(p.size());
  if (double_precision_lanes(m)) {
    const auto args = gradient_arguments(s, m, velocity);
    if (corrected)
      return fluid::vector::corrected_velocity_gradient(args, m.settings.correction_min_reciprocal_condition,
                                                        s.scratch.correction_matrices, gradient);
    fluid::vector::velocity_gradient(args, gradient);
    return 0;
  }
  return std::visit(
      [&](const auto& kernel, const auto& space) -> std::int64_t {
        if (corrected)
          return fluid::corrected_velocity_gradient<Dim>(
              kernel, space, s.neighbours, p.position, velocity, p.mass, p.density, p.kind,
              m.settings.correction_min_reciprocal_condition, s.scratch.correction_matrices, gradient);
        fluid::velocity_gradient<Dim>(kernel, space, s.neighbours, p.position, velocity, p.mass, p.density, p.kind, {},
                                      gradient);
        return 0;
      },
      m.kernel, m.space);
}

template std::vector<Stage> rate_evaluation(State<2>&, const Methods<2>&, const boundaries::WallCondition<2>&);
template void continuity_sweep(State<2>&, const Methods<2>&);
template std::string continuity_variant(const Methods<2>&);
template std::int64_t velocity_gradient(State<2>&, const Methods<2>&, std::span<const Vec<2>>, bool);
template std::vector<Stage> rate_evaluation(State<3>&, const Methods<3>&, const boundaries::WallCondition<3>&);
template void continuity_sweep(State<3>&, const Methods<3>&);
template std::string continuity_variant(const Methods<3>&);
template std::int64_t velocity_gradient(State<3>&, const Methods<3>&, std::span<const Vec<3>>, bool);

}  // namespace impulse::passes
