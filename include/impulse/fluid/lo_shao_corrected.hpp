#pragma once
// The pair pass for the paper's corrected model: Lo & Shao laminar viscosity with the
// Bonet-Lok gradient L_a grad_a W_ab (and, for CorrectAll, the corrected pressure gradient),
// with L_a computed in the same sweep instead of a separate one.
//
// L_a is only known once all neighbours are summed, but every corrected term is linear in the
// gradient, so the sums are kept with the gradient's components apart and contracted with L_a
// at the end:
//   sum_b c_ab (r_ab . L_a g_ab) v_ab = sum_jk (L_a)_jk T_jk,  T_jk = sum_b c_ab v_ab (r_ab)_j (g_ab)_k,
// (T_jk = T_kj since g_ab lies along r_ab, so the j < k terms carry (L_a)_jk + (L_a)_kj),
//   sum_b s_ab L_a g_ab = L_a sum_b s_ab g_ab,
// with M_a = sum_b V_b g_ab (x) (r_b - r_a) summed alongside. The result equals that of a
// separate Bonet-Lok pass followed by the corrected pair pass, to round-off.
#include <array>
#include <cmath>
#include <cstdint>

#include "impulse/fluid/rates.hpp"

namespace impulse::fluid {

// Writes L_a to `correction` and returns the number of fallbacks (identity used).
template <int Dim, class Correction, class Space, class Kernel, class Diffusion = NoDensityDiffusion>
std::int64_t lo_shao_corrected_rates(const Kernel& kernel, const LaminarViscosity& viscosity, const Space& space,
                                     const NeighbourList<Dim>& neighbours, const RatesInput<Dim>& in,
                                     const Vec<Dim>& gravity, double min_reciprocal_condition,
                                     std::span<Mat<Dim>> correction, const RatesOutput<Dim>& out,
                                     const Diffusion& diffusion = {}) {
  static_assert(Correction::viscous);
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double h = kernel.h;
  const double eta2 = 0.01 * h * h;
  const double four_nu = 4.0 * viscosity.kinematic_viscosity;
  const auto n = static_cast<std::int64_t>(in.position.size());
  std::int64_t fallbacks = 0;
#pragma omp parallel for reduction(+ : fallbacks) schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    const bool fluid_a = in.kind[a] == Kind::fluid;
    const bool wall_a = in.kind[a] == Kind::wall;
    const Vec<Dim> v_a = in.velocity[a];
    const double rho_a = in.density[a];
    const double p_over_rho2_a = in.pressure[a] / (rho_a * rho_a);
    double density_rate = 0.0, signal = 0.0;
    Vec<Dim> acceleration = Vec<Dim>::Zero();
    Vec<Dim> pressure_raw = Vec<Dim>::Zero();  // CorrectAll: sum before L_a
    // M_a and T_jk are symmetric in jk (r_ab grad^T is, grad W lying along r_ab), so only
    // j <= k is summed: Dim (Dim + 1) / 2 entries of M_a and as many vectors T_jk over the
    // velocity component i.
    constexpr int pairs_jk = Dim * (Dim + 1) / 2;
    std::array<double, pairs_jk> M{};
    std::array<Vec<Dim>, pairs_jk> T{};
    for (auto& t : T) t.setZero();
    for_each_pair(space, neighbours, in.position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
      if (!fluid_a && in.kind[b] != Kind::fluid) return;
      const Vec<Dim> grad = kernel_gradient<Dim>(kernel, r_ab, std::sqrt(r2));
      const double mass_b = in.mass[b];
      const Vec<Dim> v_ab = v_a - in.velocity[b];
      density_rate += mass_b * v_ab.dot(grad);  // eq. (6), uncorrected
      if (wall_a) return;
      // As in continuity_and_momentum: one division each for 1/rho_b and 1/(r^2 + 0.01 h^2).
      const double rho_b = in.density[b];
      const double inverse_rho_b = 1.0 / rho_b;
      const double volume_b = mass_b * inverse_rho_b;
      const double inverse_r2_eta2 = 1.0 / (r2 + eta2);
      if constexpr (Diffusion::enabled)
        if (fluid_a && in.kind[b] == Kind::fluid)
          density_rate += diffusion.rate(r_ab, grad, inverse_r2_eta2, rho_a, rho_b, volume_b);
      const Vec<Dim> pressure_term =
          -mass_b * (p_over_rho2_a + in.pressure[b] * (inverse_rho_b * inverse_rho_b)) * grad;
      if constexpr (Correction::pressure)
        pressure_raw += pressure_term;
      else
        acceleration += pressure_term;
      const double c = mass_b * four_nu * inverse_r2_eta2 / (rho_a + rho_b);
      const Vec<Dim> c_v_ab = c * (v_a - in.viscous_velocity[b]);
      for (int j = 0, jk = 0; j < Dim; ++j)
        for (int k = j; k < Dim; ++k, ++jk) {
          const double r_g = r_ab[j] * grad[k];  // (r_ab grad^T)_jk; M_a sums grad (x) (r_b - r_a)
          M[jk] -= volume_b * r_g;
          T[jk] += r_g * c_v_ab;
        }
      signal = std::max(signal, std::abs(h * v_ab.dot(r_ab) * inverse_r2_eta2));
    });
    Mat<Dim> L = Mat<Dim>::Identity();  // body particles: the uncorrected gradient
    if (fluid_a) {
      Mat<Dim> M_full;
      for (int j = 0, jk = 0; j < Dim; ++j)
        for (int k = j; k < Dim; ++k, ++jk) M_full(j, k) = M_full(k, j) = M[jk];
      fallbacks += !invert_or_fall_back<Dim>(M_full, min_reciprocal_condition, L);
    }
    if (!wall_a) {
      for (int j = 0, jk = 0; j < Dim; ++j)
        for (int k = j; k < Dim; ++k, ++jk) acceleration += (j == k ? L(j, j) : L(j, k) + L(k, j)) * T[jk];
      if constexpr (Correction::pressure) acceleration += L * pressure_raw;
    }
    correction[a] = L;
    out.density_rate[a] = density_rate;
    out.acceleration[a] = fluid_a ? Vec<Dim>(acceleration + gravity) : wall_a ? Vec<Dim>::Zero() : acceleration;
    out.viscous_signal[a] = signal;
  }
  return fallbacks;
}

}  // namespace impulse::fluid
