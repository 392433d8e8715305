#pragma once
// Pair weights that make the central viscous term isotropic on any particle arrangement
// (docs/paper-notes.md, note 13).
//
// The central term (central_viscosity.hpp) is built from the kernel's fourth moments
//   Q_ijkl(a) = sum_b V_b F_ab r_ab^2 rhat_i rhat_j rhat_k rhat_l,   F_ab r_ab^2 = -grad_a W_ab . r_ab
// (each pair's times r^2 / (r^2 + 0.01 h^2), the term's softened denominator),
// which the continuum makes isotropic, Q = (delta_ij delta_kl + delta_ik delta_jl + delta_il delta_jk) / (d + 2);
// that value is what xi = 2 (d + 2) is derived from. A square lattice at h = 1.3 dp is far from it
// (a shear along the axes then feels 14 % too little viscosity, one at 45 degrees 41 % too much).
// Each particle gets a symmetric 4-tensor A_a, stored as the coefficients of the quartic
// monomials of rhat, solved so that the weighted moments
//   sum_b V_b F_ab r_ab^2 (rhat^4)_k (A_a : rhat^4)
// equal the isotropic ones; the pair's weight is w_ab = (A_a + A_b) : rhat^4 / 2. It is the same
// for ab and ba and depends on the pair's direction only through rhat^4, so the pair force stays
// along r_ab and antisymmetric: linear and angular momentum are kept exactly as before.
//
// Where the support is cut (a free surface, the outer wall layers) the solved weights would
// make up for the missing half of the support, which the uncorrected term does not try either;
// there A_a falls back toward the unit weight (A : rhat^4 = 1) by the Shepard sum
// K_a = sum_b V_b W_ab (self included): the solved tensor at K_a >= full_support, the unit one at
// K_a <= cut_support, linear in between.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <span>

#include "impulse/kernels.hpp"
#include "impulse/neighbours/pairs.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid {

// The number of quartic monomials x^i y^j (z^k), i + j (+ k) = 4.
template <int Dim>
inline constexpr int quartic_terms = Dim == 2 ? 5 : 15;

template <int Dim>
using Quartic = Eigen::Matrix<double, quartic_terms<Dim>, 1>;

// fn(k, i, j, l) for the k-th quartic monomial x^i y^j z^l (l = 0 in 2D), in the order x^4,
// x^3 y, ... (lexicographic in the exponents of x, then y, descending).
template <int Dim, class Fn>
constexpr void for_each_quartic(Fn&& fn) {
  int k = 0;
  for (int i = 4; i >= 0; --i)
    for (int j = 4 - i; j >= (Dim == 2 ? 4 - i : 0); --j) fn(k++, i, j, 4 - i - j);
}

// The quartic monomials of r.
template <int Dim>
inline Quartic<Dim> quartic_monomials(const Vec<Dim>& r) {
  Quartic<Dim> m;
  if constexpr (Dim == 2) {
    const double x = r.x(), y = r.y(), x2 = x * x, y2 = y * y;
    m << x2 * x2, x2 * x * y, x2 * y2, x * y2 * y, y2 * y2;
  } else {
    double x[5], y[5], z[5];  // the powers 0..4
    x[0] = y[0] = z[0] = 1.0;
    for (int p = 1; p < 5; ++p) x[p] = x[p - 1] * r.x(), y[p] = y[p - 1] * r.y(), z[p] = z[p - 1] * r.z();
    for_each_quartic<Dim>([&](int k, int i, int j, int l) { m[k] = x[i] * y[j] * z[l]; });
  }
  return m;
}

// The coefficients of |r|^4 = (x^2 + y^2 (+ z^2))^2: the unit weight, A : rhat^4 = 1. Only even
// exponents appear, with the multinomial coefficient 2! / ((i/2)! (j/2)! (l/2)!).
template <int Dim>
inline Quartic<Dim> unit_weight() {
  Quartic<Dim> a = Quartic<Dim>::Zero();
  const double factorial[] = {1, 1, 2};
  for_each_quartic<Dim>([&](int k, int i, int j, int l) {
    if (i % 2 == 0 && j % 2 == 0 && l % 2 == 0) a[k] = 2.0 / (factorial[i / 2] * factorial[j / 2] * factorial[l / 2]);
  });
  return a;
}

// The isotropic fourth moments, one per monomial: (1 / (d + 2)) times the number of ways to
// pair the monomial's indices, (i - 1)!! (j - 1)!! (l - 1)!! (3 for x^4, 1 for x^2 y^2, 0 for an
// odd exponent).
template <int Dim>
inline Quartic<Dim> isotropic_moments() {
  Quartic<Dim> t = Quartic<Dim>::Zero();
  const double double_factorial[] = {1, 1, 1, 3, 3};  // (n - 1)!! for n = 0..4
  for_each_quartic<Dim>([&](int k, int i, int j, int l) {
    if (i % 2 == 0 && j % 2 == 0 && l % 2 == 0)
      t[k] = double_factorial[i] * double_factorial[j] * double_factorial[l] / (Dim + 2.0);
  });
  return t;
}

// w_ab = (A_a + A_b) : rhat^4 / 2, from r_ab and |r_ab|^2.
template <int Dim>
inline double pair_weight(const Quartic<Dim>& a, const Quartic<Dim>& b, const Vec<Dim>& r_ab, double r2) {
  return 0.5 * (a + b).dot(quartic_monomials<Dim>(r_ab)) / (r2 * r2);
}

struct IsotropicWeightLimits {
  double full_support = 0.97;  // Shepard sum from which the solved weights are used
  double cut_support = 0.85;   // Shepard sum up to which the unit weight is used
};

// Pass: A_a for every particle. Returns the number of particles at which the weights are not
// (or not wholly) the solved ones.
template <int Dim, class Kernel, class Space>
std::int64_t isotropic_weights(const Kernel& kernel, const Space& space, const NeighbourList<Dim>& neighbours,
                               std::span<const Vec<Dim>> position, std::span<const double> mass,
                               std::span<const double> density, const IsotropicWeightLimits& limits,
                               std::span<Quartic<Dim>> weights) {
  using Matrix = Eigen::Matrix<double, quartic_terms<Dim>, quartic_terms<Dim>>;
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double self = kernel.value(0.0);
  const double eta2 = 0.01 * kernel.h * kernel.h;
  const Quartic<Dim> unit = unit_weight<Dim>(), target = isotropic_moments<Dim>();
  const auto n = static_cast<std::int64_t>(position.size());
  std::int64_t blended = 0;
#pragma omp parallel for reduction(+ : blended) schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    Matrix M = Matrix::Zero();
    double shepard = self * mass[a] / density[a];
    for_each_pair(space, neighbours, position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                    if (r2 == 0.0) return;
                    const double r = std::sqrt(r2);
                    const double volume = mass[b] / density[b];
                    shepard += volume * kernel.value(r);
                    const double moment = -volume * kernel_gradient_factor(kernel, r) * r2 * r2 / (r2 + eta2);
                    const Quartic<Dim> m = quartic_monomials<Dim>(r_ab) / (r2 * r2);
                    const Quartic<Dim> weighted = moment * m;
                    for (int j = 0; j < quartic_terms<Dim>; ++j)  // the lower triangle, which LLT reads
                      for (int i = j; i < quartic_terms<Dim>; ++i) M(i, j) += weighted[i] * m[j];
                  });
    const double s = std::clamp((shepard - limits.cut_support) / (limits.full_support - limits.cut_support), 0.0, 1.0);
    Quartic<Dim> solved = unit;
    if (s > 0.0) {
      const Eigen::LLT<Matrix> llt(M);  // M is positive definite wherever the support has enough directions
      if (llt.info() == Eigen::Success) {
        solved = llt.solve(target);
        if (!solved.allFinite()) solved = unit;
      }
    }
    weights[a] = s * solved + (1.0 - s) * unit;
    blended += s < 1.0;
  }
  return blended;
}

}  // namespace impulse::fluid
