#pragma once
// The pair pass for the paper's corrected model: Lo & Shao laminar viscosity with the
// Bonet-Lok gradient L_a grad_a W_ab (and, for CorrectAll, the corrected pressure gradient),
// with L_a computed in the same sweep instead of a separate one.
//
// L_a is only known once all neighbours are summed, but every corrected term is linear in the
// gradient, so the sums are kept with the gradient's components apart and contracted with L_a
// at the end. With g_ab = F_ab r_ab (F = W'(r)/r) and w_ab = c_ab F_ab:
//   sum_b c_ab (r_ab . L_a g_ab) v_ab = sum_j (L_a)_jj T_jj + sum_{j<k} ((L_a)_jk + (L_a)_kj) T_jk,
//   T_jk = sum_b w_ab (r_ab)_j (r_ab)_k v_ab,
//   M_a = sum_b V_b g_ab (x) (r_b - r_a) = -sum_b V_b F_ab r_ab r_ab^T   (symmetric),
//   sum_b s_ab L_a g_ab = L_a sum_b s_ab g_ab   (CorrectAll's pressure term),
// so a pair adds Dim (Dim + 1) / 2 products r_j r_k, weighted once for M_a and once per velocity
// component for T: the squares as one vector (r_ab squared componentwise), the j < k products
// apart. The result equals that of a separate Bonet-Lok pass followed by the corrected pair
// pass, to round-off.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>

#include "impulse/fluid/rates.hpp"

namespace impulse::fluid {

// The pairs of axes j < k, numbered jk = 0, 1, ...: the cross products' entries of the sums below.
template <int Dim>
constexpr std::array<std::array<int, 2>, Dim*(Dim - 1) / 2> axis_pairs() {
  std::array<std::array<int, 2>, Dim*(Dim - 1) / 2> out{};
  for (int j = 0, jk = 0; j < Dim; ++j)
    for (int k = j + 1; k < Dim; ++k, ++jk) out[static_cast<std::size_t>(jk)] = {j, k};
  return out;
}

// fn(j, k, jk) for those pairs.
template <int Dim, class Fn>
inline void for_each_axis_pair(Fn&& fn) {
  constexpr auto pairs = axis_pairs<Dim>();
  for (int jk = 0; jk < static_cast<int>(pairs.size()); ++jk) fn(pairs[jk][0], pairs[jk][1], jk);
}

// One particle's sums over its pairs, before L_a is known (the names of the comment above).
template <int Dim>
struct LoShaoCorrectedSums {
  static constexpr int cross_count = Dim * (Dim - 1) / 2;
  using Squares = Eigen::Array<double, Dim, 1>;
  using Crosses = Eigen::Array<double, cross_count, 1>;
  double density_rate = 0.0, signal = 0.0;
  Vec<Dim> acceleration = Vec<Dim>::Zero();  // the uncorrected terms
  Vec<Dim> pressure_raw = Vec<Dim>::Zero();  // CorrectAll: the pressure term before L_a
  Squares M_squares = Squares::Zero();       // M_a's diagonal
  Crosses M_crosses = Crosses::Zero();       // and its entries j < k
  Mat<Dim> T_squares = Mat<Dim>::Zero();     // column i: sum_b w_ab (v_ab)_i (r_ab squared)
  Eigen::Matrix<double, Dim, cross_count> T_crosses = Eigen::Matrix<double, Dim, cross_count>::Zero();
};

// L_a from the sums (I off the fluid, or where M_a falls back), then a's rates with the
// corrected terms contracted with it; returns whether M_a was inverted (always true off the fluid).
template <int Dim, class Correction>
bool finish_lo_shao_corrected(const LoShaoCorrectedSums<Dim>& s, Kind kind, const Vec<Dim>& gravity,
                              double min_reciprocal_condition, Mat<Dim>& L, double& density_rate,
                              Vec<Dim>& acceleration, double& signal) {
  const bool fluid_a = kind == Kind::fluid, wall_a = kind == Kind::wall;
  bool inverted = true;
  L.setIdentity();  // body particles: the uncorrected gradient
  if (fluid_a) {
    Mat<Dim> M = s.M_squares.matrix().asDiagonal();
    for_each_axis_pair<Dim>([&](int j, int k, int jk) { M(j, k) = M(k, j) = s.M_crosses[jk]; });
    inverted = invert_or_fall_back<Dim>(M, min_reciprocal_condition, L);
  }
  Vec<Dim> sum = s.acceleration;
  if (!wall_a) {
    Eigen::Matrix<double, LoShaoCorrectedSums<Dim>::cross_count, 1> L_crosses;  // (L_a)_jk + (L_a)_kj, j < k
    for_each_axis_pair<Dim>([&](int j, int k, int jk) { L_crosses[jk] = L(j, k) + L(k, j); });
    sum += s.T_squares.transpose() * L.diagonal() + s.T_crosses * L_crosses;
    if constexpr (Correction::pressure) sum += L * s.pressure_raw;
  }
  density_rate = s.density_rate;
  acceleration = fluid_a ? Vec<Dim>(sum + gravity) : wall_a ? Vec<Dim>::Zero() : sum;
  signal = s.signal;
  return inverted;
}

// Writes L_a to `correction` and returns the number of fallbacks (identity used).
template <int Dim, class Correction, class Space, class Kernel, class Diffusion = NoDensityDiffusion>
std::int64_t lo_shao_corrected_rates(const Kernel& kernel, const LaminarViscosity& viscosity, const Space& space,
                                     const NeighbourList<Dim>& neighbours, const RatesInput<Dim>& in,
                                     const Vec<Dim>& gravity, double min_reciprocal_condition,
                                     std::span<Mat<Dim>> correction, const RatesOutput<Dim>& out,
                                     const Diffusion& diffusion = {}) {
  static_assert(Correction::viscous);
  using Sums = LoShaoCorrectedSums<Dim>;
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
    Sums s;
    for_each_pair(space, neighbours, in.position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                    if (!fluid_a && in.kind[b] != Kind::fluid) return;
                    const double F = kernel_gradient_factor(kernel, std::sqrt(r2));  // grad_a W_ab = F r_ab
                    const Vec<Dim> grad = F * r_ab;
                    const double mass_b = in.mass[b];
                    const Vec<Dim> v_ab = v_a - in.velocity[b];
                    s.density_rate += mass_b * v_ab.dot(grad);  // eq. (6), uncorrected
                    if (wall_a) return;
                    // As in continuity_and_momentum: one division each for 1/rho_b and 1/(r^2 + 0.01 h^2).
                    const double rho_b = in.density[b];
                    const double inverse_rho_b = 1.0 / rho_b;
                    const double volume_b = mass_b * inverse_rho_b;
                    const double inverse_r2_eta2 = 1.0 / (r2 + eta2);
                    if constexpr (Diffusion::enabled)
                      if (fluid_a && in.kind[b] == Kind::fluid)
                        s.density_rate += diffusion.rate(r_ab, grad, inverse_r2_eta2, rho_a, rho_b, volume_b);
                    const Vec<Dim> pressure_term =
                        -mass_b * (p_over_rho2_a + in.pressure[b] * (inverse_rho_b * inverse_rho_b)) * grad;
                    if constexpr (Correction::pressure)
                      s.pressure_raw += pressure_term;
                    else
                      s.acceleration += pressure_term;
                    const typename Sums::Squares squares = r_ab.array().square();
                    typename Sums::Crosses crosses;
                    for_each_axis_pair<Dim>([&](int j, int k, int jk) { crosses[jk] = r_ab[j] * r_ab[k]; });
                    const double volume_F = volume_b * F;
                    s.M_squares -= volume_F * squares;
                    s.M_crosses -= volume_F * crosses;
                    const double c = mass_b * four_nu * inverse_r2_eta2 / (rho_a + rho_b);
                    const Vec<Dim> w_v_ab = (c * F) * (v_a - in.viscous_velocity[b]);
                    s.T_squares.noalias() += squares.matrix() * w_v_ab.transpose();
                    s.T_crosses.noalias() += w_v_ab * crosses.matrix().transpose();
                    s.signal = std::max(s.signal, std::abs(h * v_ab.dot(r_ab) * inverse_r2_eta2));
                  });
    fallbacks +=
        !finish_lo_shao_corrected<Dim, Correction>(s, in.kind[a], gravity, min_reciprocal_condition, correction[a],
                                                   out.density_rate[a], out.acceleration[a], out.viscous_signal[a]);
  }
  return fallbacks;
}

}  // namespace impulse::fluid
