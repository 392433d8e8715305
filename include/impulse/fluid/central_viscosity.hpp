#pragma once
// Laminar viscosity as a central pair force (Monaghan & Cleary; docs/paper-notes.md, note 12):
//   a_a += sum_b m_b xi nu_ab / rhobar_ab (v_ab . r_ab) / (|r_ab|^2 + 0.01 h^2) grad_a W_ab,
//   xi = 2 (d + 2),  rhobar_ab = (rho_a + rho_b) / 2,
// which for a smooth field tends to nu (lap v + 2 grad div v): xi makes the Laplacian exact for
// the continuum kernel sum, and the grad div part is a bulk viscosity that a weakly compressible
// flow barely feels. The force on a from b is along r_ab and opposite to the force on b from a,
// so the pair conserves linear and angular momentum exactly, whatever nu_ab is: a rigid rotation
// (v_ab . r_ab = 0) feels no force at all.
//
// With the sub-particle-scale model (Dalrymple & Rogers 2006, note 4) the eddy viscosity is the
// pair's arithmetic mean, nu_ab = nu0 + (nu_t,a + nu_t,b) / 2, nu_t = (C_s Delta)^2 |S|, and the
// isotropic part of the SPS stress, tau_iso / rho = -(2/3) C_I Delta^2 |S|^2 I = -k I, enters as
// a pressure: -sum_b m_b (k_a / rho_a + k_b / rho_b) grad_a W_ab. Both terms stay central; S only
// sets their size, so it is taken from the uncorrected velocity gradient.
#include <cmath>
#include <cstdint>
#include <span>

#include "impulse/fluid/pair.hpp"
#include "impulse/fluid/sps_turbulence.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid {

struct CentralViscosity {
  static constexpr const char* name = "laminar (central)";
  double kinematic_viscosity;  // nu0, m^2/s

  // `pair_viscosity` is nu_ab, m^2/s.
  template <int Dim>
  static Vec<Dim> acceleration(const Pair<Dim>& p, double pair_viscosity) {
    constexpr double xi = 2.0 * (Dim + 2);
    const double factor =
        2.0 * xi * pair_viscosity * p.v_ab.dot(p.r_ab) * p.inverse_r2_eta2 / (p.density_a + p.density_b);
    return p.mass_b * factor * p.grad_w;
  }

  template <int Dim>
  Vec<Dim> acceleration(const Pair<Dim>& p) const {
    return acceleration(p, kinematic_viscosity);
  }
};

struct CentralSpsViscosity {
  static constexpr const char* name = "laminar (central) + SPS";
  CentralViscosity laminar;
  SpsConstants sps;
};

// Pass: nu_t and k = (2/3) C_I Delta^2 |S|^2 of every fluid particle from its velocity gradient
// (zero for walls and bodies, which carry no eddy viscosity of their own).
template <int Dim>
void eddy_viscosity(const SpsConstants& c, std::span<const Kind> kind, std::span<const Mat<Dim>> velocity_gradient,
                    std::span<double> eddy_viscosity, std::span<double> sps_isotropic) {
  const auto n = static_cast<std::int64_t>(kind.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    if (kind[a] != Kind::fluid) {
      eddy_viscosity[a] = sps_isotropic[a] = 0.0;
      continue;
    }
    const double strain_rate2 = StrainRate<Dim>(velocity_gradient[a]).norm2;
    eddy_viscosity[a] = c.eddy_viscosity(strain_rate2);
    sps_isotropic[a] = c.isotropic(strain_rate2);
  }
}

}  // namespace impulse::fluid
