#pragma once
// The pair pass of WCSPH: density rate (continuity, paper eq. 6) and acceleration (momentum,
// paper eqs. 5 and 11: pressure, viscosity, SPS stress, gravity) of every particle, in one
// sweep over the neighbour list so each pair's kernel gradient is computed once.
//
// Gather form: particle a sums over its neighbours b and writes only its own entries, so the
// pass needs no atomics and gives the same bits for any thread count. Without the Bonet-Lok
// correction the pair terms are antisymmetric in a and b, so total linear momentum is
// conserved to round-off; the correction (L_a differs from L_b) gives that up, as the paper says.
//
// Dynamic boundary particles (Crespo et al. 2007; note 7 of docs/paper-notes.md) take part as neighbours
// like fluid; their own density rate sums over fluid neighbours only (boundary particles do
// not interact with each other). Wall particles get no acceleration; a body particle gets the
// acceleration its fluid neighbours give it, without gravity and with the uncorrected
// gradient (the correction passes leave L = I off the fluid): the same pair terms with the opposite sign, so the
// fluid's force on the body is sum_a m_a a_a over its particles (bodies/body.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>
#include <variant>

#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/central_viscosity.hpp"
#include "impulse/fluid/density_diffusion.hpp"
#include "impulse/fluid/isotropic_weights.hpp"
#include "impulse/fluid/pair.hpp"
#include "impulse/fluid/viscosity.hpp"
#include "impulse/kernels.hpp"
#include "impulse/neighbours/pairs.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid {

template <int Dim>
struct RatesInput {
  std::span<const Vec<Dim>> position;
  std::span<const Vec<Dim>> velocity;
  std::span<const double> density;
  std::span<const double> pressure;
  std::span<const double> sound_speed;
  std::span<const double> mass;
  std::span<const Kind> kind;
  std::span<const Vec<Dim>> viscous_velocity;            // what the viscous terms see (walls mirrored or not)
  std::span<const Mat<Dim>> correction = {};             // L_a, when a correction is on
  std::span<const Mat<Dim>> sps_stress = {};             // tau/rho, for SPS and the stress form
  std::span<const double> eddy_viscosity = {};           // nu_t, m^2/s, for the central form with SPS
  std::span<const double> sps_isotropic = {};            // k = (2/3) C_I Delta^2 |S|^2, m^2/s^2, likewise
  std::span<const Quartic<Dim>> isotropic_weights = {};  // A_a, for the central forms when on
};

template <int Dim>
struct RatesOutput {
  std::span<double> density_rate;    // kg/m^3/s
  std::span<Vec<Dim>> acceleration;  // m/s^2
  std::span<double> viscous_signal;  // max_b |h v_ab.r_ab / (r_ab^2 + 0.01h^2)|, m/s (time step)
};

// The (viscosity, correction) pairs continuity_and_momentum is compiled for: the loader refuses
// "bonet_lok" with artificial viscosity and any correction with the central forms, and the
// corrected Lo & Shao term has a fused pass of its own (lo_shao_corrected.hpp).
template <class Viscosity, class Correction>
constexpr bool generic_pair_pass() {
  constexpr bool central =
      std::is_same_v<Viscosity, CentralViscosity> || std::is_same_v<Viscosity, CentralSpsViscosity>;
  constexpr bool refused =
      (std::is_same_v<Viscosity, ArtificialViscosity> && std::is_same_v<Correction, CorrectViscous>) ||
      (central && !std::is_same_v<Correction, NoCorrection>);
  constexpr bool fused = std::is_same_v<Viscosity, LaminarViscosity> && Correction::viscous;
  return !refused && !fused;
}

// The models whose pair term needs only the pair (artificial, Lo & Shao, central laminar); the
// others (laminar + SPS, the stress form, central + SPS) read a stress or an eddy viscosity per
// particle from a pass before the pair pass.
template <class Model>
concept PairOnlyViscosity = requires(const Model& model, const Pair<2>& p2, const Pair<3>& p3) {
  model.acceleration(p2);
  model.acceleration(p3);
};
inline bool pair_only(const AnyViscosity& viscosity) {
  return std::visit([](const auto& model) { return PairOnlyViscosity<std::decay_t<decltype(model)>>; }, viscosity);
}

template <int Dim, PairOnlyViscosity Model>
inline Vec<Dim> viscous_acceleration(const Model& model, const Pair<Dim>& p, const RatesInput<Dim>&, std::size_t,
                                     std::size_t) {
  return model.acceleration(p);
}

// Laminar term plus the SPS stress term sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab.
template <int Dim>
inline Vec<Dim> viscous_acceleration(const LaminarSpsViscosity& model, const Pair<Dim>& p, const RatesInput<Dim>& in,
                                     std::size_t a, std::size_t b) {
  const Mat<Dim> stress = in.sps_stress[b] / p.density_b + in.sps_stress[a] / p.density_a;
  return model.laminar.acceleration(p) + p.mass_b * (stress * p.grad_w);
}

// Only the stress term: sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab.
template <int Dim>
inline Vec<Dim> viscous_acceleration(const StressViscosity&, const Pair<Dim>& p, const RatesInput<Dim>& in,
                                     std::size_t a, std::size_t b) {
  const Mat<Dim> stress = in.sps_stress[b] / p.density_b + in.sps_stress[a] / p.density_a;
  return p.mass_b * (stress * p.grad_w);
}

// The central form's pair weight w_ab (isotropic_weights.hpp), 1 when the weights are off.
template <int Dim>
inline double central_weight(const Pair<Dim>& p, const RatesInput<Dim>& in, std::size_t a, std::size_t b) {
  return in.isotropic_weights.empty()
             ? 1.0
             : pair_weight<Dim>(in.isotropic_weights[a], in.isotropic_weights[b], p.r_ab, p.r2);
}

template <int Dim>
inline Vec<Dim> viscous_acceleration(const CentralViscosity& model, const Pair<Dim>& p, const RatesInput<Dim>& in,
                                     std::size_t a, std::size_t b) {
  return CentralViscosity::acceleration(p, central_weight(p, in, a, b) * model.kinematic_viscosity);
}

// The central laminar term with nu0 + the pair's mean eddy viscosity, and the isotropic SPS
// stress as a pressure (central_viscosity.hpp).
template <int Dim>
inline Vec<Dim> viscous_acceleration(const CentralSpsViscosity& model, const Pair<Dim>& p, const RatesInput<Dim>& in,
                                     std::size_t a, std::size_t b) {
  const double pair_viscosity = model.laminar.kinematic_viscosity + 0.5 * (in.eddy_viscosity[a] + in.eddy_viscosity[b]);
  const double isotropic = in.sps_isotropic[a] / p.density_a + in.sps_isotropic[b] / p.density_b;
  return CentralViscosity::acceleration(p, central_weight(p, in, a, b) * pair_viscosity) -
         (p.mass_b * isotropic) * p.grad_w;
}

// The continuity equation alone (eq. 6, with the density diffusion term when on), for the
// integrators that update the density in a sweep of its own: the same pairs and rules as
// continuity_and_momentum's density rate (boundary particles sum over fluid neighbours only).
template <int Dim, class Space, class Kernel, class Diffusion = NoDensityDiffusion>
void continuity(const Kernel& kernel, const Space& space, const NeighbourList<Dim>& neighbours,
                const RatesInput<Dim>& in, std::span<double> density_rate, const Diffusion& diffusion = {}) {
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double eta2 = 0.01 * kernel.h * kernel.h;
  const auto n = static_cast<std::int64_t>(in.position.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    const bool fluid_a = in.kind[a] == Kind::fluid;
    const Vec<Dim> v_a = in.velocity[a];
    const double rho_a = in.density[a];
    double rate = 0.0;
    for_each_pair(space, neighbours, in.position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                    const bool fluid_b = in.kind[b] == Kind::fluid;
                    if (!fluid_a && !fluid_b) return;
                    const Vec<Dim> grad = kernel_gradient<Dim>(kernel, r_ab, std::sqrt(r2));
                    const double mass_b = in.mass[b];
                    rate += mass_b * (v_a - in.velocity[b]).dot(grad);
                    if constexpr (Diffusion::enabled)
                      if (fluid_a && fluid_b) {
                        const double rho_b = in.density[b];
                        rate += diffusion.rate(r_ab, grad, 1.0 / (r2 + eta2), rho_a, rho_b, mass_b / rho_b);
                      }
                  });
    density_rate[a] = rate;
  }
}

template <int Dim, class Correction, class Space, class Kernel, class Viscosity, class Diffusion = NoDensityDiffusion>
void continuity_and_momentum(const Kernel& kernel, const Viscosity& viscosity, const Space& space,
                             const NeighbourList<Dim>& neighbours, const RatesInput<Dim>& in, const Vec<Dim>& gravity,
                             const RatesOutput<Dim>& out, const Diffusion& diffusion = {}) {
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double h = kernel.h;
  const double eta2 = 0.01 * h * h;
  const auto n = static_cast<std::int64_t>(in.position.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    const bool fluid_a = in.kind[a] == Kind::fluid;
    const bool wall_a = in.kind[a] == Kind::wall;
    const Vec<Dim> v_a = in.velocity[a];
    const double rho_a = in.density[a];
    const double p_over_rho2_a = in.pressure[a] / (rho_a * rho_a);
    double density_rate = 0.0;
    Vec<Dim> acceleration = Vec<Dim>::Zero();
    double signal = 0.0;
    for_each_pair(space, neighbours, in.position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                    if (!fluid_a && in.kind[b] != Kind::fluid) return;
                    const Vec<Dim> grad = kernel_gradient<Dim>(kernel, r_ab, std::sqrt(r2));
                    const double mass_b = in.mass[b];
                    const Vec<Dim> v_ab = v_a - in.velocity[b];
                    density_rate += mass_b * v_ab.dot(grad);  // eq. (6)
                    if (wall_a) return;
                    // Divisions sit on the pass's longest dependency chains: one each for 1/rho_b and
                    // 1/(r^2 + 0.01 h^2) serves every term below.
                    const double rho_b = in.density[b];
                    const double inverse_rho_b = 1.0 / rho_b;
                    const double inverse_r2_eta2 = 1.0 / (r2 + eta2);
                    if constexpr (Diffusion::enabled)
                      if (fluid_a && in.kind[b] == Kind::fluid)
                        density_rate +=
                            diffusion.rate(r_ab, grad, inverse_r2_eta2, rho_a, rho_b, mass_b * inverse_rho_b);
                    Vec<Dim> grad_corrected = grad;
                    if constexpr (Correction::viscous) grad_corrected = in.correction[a] * grad;  // L = I off the fluid
                    const double p_over_rho2_b = in.pressure[b] * (inverse_rho_b * inverse_rho_b);
                    const Vec<Dim>& grad_pressure = Correction::pressure ? grad_corrected : grad;
                    acceleration -= mass_b * (p_over_rho2_a + p_over_rho2_b) * grad_pressure;  // eq. (5)
                    const Pair<Dim> pair{r_ab,
                                         v_a - in.viscous_velocity[b],
                                         grad_corrected,
                                         r2,
                                         inverse_r2_eta2,
                                         rho_a,
                                         rho_b,
                                         in.sound_speed[a],
                                         in.sound_speed[b],
                                         mass_b};
                    acceleration += viscous_acceleration(viscosity, pair, in, static_cast<std::size_t>(a), b);
                    signal = std::max(signal, std::abs(h * v_ab.dot(r_ab) * inverse_r2_eta2));
                  });
    out.density_rate[a] = density_rate;
    out.acceleration[a] = fluid_a ? Vec<Dim>(acceleration + gravity) : wall_a ? Vec<Dim>::Zero() : acceleration;
    out.viscous_signal[a] = signal;
  }
}

}  // namespace impulse::fluid
