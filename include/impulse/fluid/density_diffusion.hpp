#pragma once
// delta-SPH density diffusion of Molteni & Colagrossi (2009), a term of the continuity equation:
//   drho_a/dt += delta h c0 sum_b V_b psi_ab . grad_a W_ab,
//   psi_ab = 2 (rho_b - rho_a) (r_b - r_a) / (|r_ab|^2 + 0.01 h^2),
// between fluid particles only. It diffuses the high-frequency density noise of WCSPH that
// the continuity equation accumulates (and that the pressure turns into noise) in place of,
// or beside, the Shepard filter. delta = 0.1 is the usual value.
#include "impulse/vector.hpp"

namespace impulse::fluid {

struct NoDensityDiffusion {
  static constexpr bool enabled = false;
  template <int Dim>
  double rate(const Vec<Dim>&, double, const Vec<Dim>&, double, double, double) const {
    return 0.0;
  }
};

struct MolteniColagrossiDiffusion {
  static constexpr bool enabled = true;
  double delta_h_c0;  // delta * h * c0, m^2/s
  double eta2;        // 0.01 h^2

  // Contribution of neighbour b to particle a's density rate.
  template <int Dim>
  double rate(const Vec<Dim>& r_ab, double r2, const Vec<Dim>& grad_w, double rho_a, double rho_b,
              double volume_b) const {
    // psi_ab . grad W with (r_b - r_a) = -r_ab
    return -delta_h_c0 * volume_b * 2.0 * (rho_b - rho_a) * r_ab.dot(grad_w) / (r2 + eta2);
  }
};

}  // namespace impulse::fluid
