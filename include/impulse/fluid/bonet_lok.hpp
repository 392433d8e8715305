#pragma once
// Bonet & Lok (1999) kernel-gradient correction, paper eq. (13) with note 5 of docs/paper-notes.md:
//   M_a = sum_b (m_b/rho_b) grad_a W_ab (x) (r_b - r_a),   L_a = M_a^{-1},
// so that sum_b V_b (f_b - f_a) L_a grad_a W_ab is exact for any linear f. The paper applies
// L_a grad W to the viscous terms only (CorrectViscous); CorrectAll applies it to the pressure
// gradient as well, for comparison. Where M_a is ill-conditioned (free surface, corners, few
// neighbours) L_a falls back to the identity: when sigma_min/sigma_max of M_a is below the
// scene's /viscosity/correction_min_reciprocal_condition.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <variant>

#include "impulse/kernels.hpp"
#include "impulse/neighbours/pairs.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid {

enum class CorrectionMode { none, viscous, all };

// sigma_min / sigma_max of M: closed form in 2D (the eigenvalues of M^T M), SVD otherwise.
template <int Dim>
inline double reciprocal_condition(const Mat<Dim>& M) {
  if constexpr (Dim == 2) {
    const double s = M.squaredNorm();            // sigma_max^2 + sigma_min^2
    const double d = std::abs(M.determinant());  // sigma_max sigma_min
    const double root = std::sqrt(std::max(0.0, s * s - 4.0 * d * d));
    const double largest2 = 0.5 * (s + root);
    return largest2 > 0.0 ? d / largest2 : 0.0;  // sigma_min / sigma_max = d / sigma_max^2
  } else {
    const auto sigma = Eigen::JacobiSVD<Mat<Dim>>(M).singularValues();
    return sigma[0] > 0.0 ? sigma[Dim - 1] / sigma[0] : 0.0;
  }
}

// Correction policies: compile-time switches of the pair pass.
struct NoCorrection {
  static constexpr const char* name = "uncorrected";
  static constexpr bool viscous = false, pressure = false;
};
struct CorrectViscous {
  static constexpr const char* name = "Bonet-Lok in the viscous term";
  static constexpr bool viscous = true, pressure = false;
};
struct CorrectAll {
  static constexpr const char* name = "Bonet-Lok in every gradient";
  static constexpr bool viscous = true, pressure = true;
};
using AnyCorrection = std::variant<NoCorrection, CorrectViscous, CorrectAll>;

// L_a from M_a, or the identity where M_a is ill-conditioned (returns false then): where
// sigma_min / sigma_max < min_reciprocal_condition, or M_a is singular or not finite.
template <int Dim>
inline bool invert_or_fall_back(const Mat<Dim>& M, double min_reciprocal_condition, Mat<Dim>& L) {
  const double rcond = reciprocal_condition<Dim>(M);
  if (rcond >= min_reciprocal_condition && rcond > 0.0 && std::isfinite(rcond)) {
    L = M.inverse();
    return true;
  }
  L.setIdentity();
  return false;
}

// Pass: L_a for every particle (identity for walls and where ill-conditioned). Returns the
// number of fluid particles that fell back to the uncorrected gradient.
template <int Dim, class Kernel, class Space>
std::int64_t bonet_lok_matrices(const Kernel& kernel, const Space& space, const NeighbourList<Dim>& neighbours,
                                std::span<const Vec<Dim>> position, std::span<const double> mass,
                                std::span<const double> density, std::span<const Kind> kind,
                                double min_reciprocal_condition, std::span<Mat<Dim>> correction) {
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const auto n = static_cast<std::int64_t>(position.size());
  std::int64_t fallbacks = 0;
#pragma omp parallel for reduction(+ : fallbacks) schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    correction[a].setIdentity();
    if (kind[a] != Kind::fluid) continue;
    Mat<Dim> M = Mat<Dim>::Zero();
    for_each_pair(space, neighbours, position, support2, static_cast<std::size_t>(a),
                  [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                    const Vec<Dim> grad = kernel_gradient<Dim>(kernel, r_ab, std::sqrt(r2));
                    M -= (mass[b] / density[b]) * grad * r_ab.transpose();  // grad (x) (r_b - r_a)
                  });
    fallbacks += !invert_or_fall_back<Dim>(M, min_reciprocal_condition, correction[a]);
  }
  return fallbacks;
}

}  // namespace impulse::fluid
