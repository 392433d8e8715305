#pragma once
// Sub-particle-scale (SPS) turbulence of Dalrymple & Rogers (2006), paper eqs. (10)-(11) with
// note 4 of docs/paper-notes.md: a Smagorinsky eddy viscosity from the SPH strain rate,
//   S = (grad v + grad v^T)/2,  |S| = (2 S:S)^(1/2),  nu_t = (C_s Delta)^2 |S|,
//   tau/rho = 2 nu_t S - (2/3) C_I Delta^2 |S|^2 I,
// (the SPS kinetic energy k of Dalrymple & Rogers' -(2/3) k I is modelled by the C_I term, as in
// SPHysics) and the stress enters the momentum equation as
//   sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab,
// on top of the laminar term.
#include <cmath>
#include <cstdint>
#include <span>

#include "impulse/fluid/laminar_viscosity.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid {

struct SpsConstants {
  double smagorinsky = 0.12;  // C_s
  double blin = 0.0066;       // C_I
  double filter_width = 0.0;  // Delta, m: a scene's is dp unless it gives another (scene/load_viscosity.cpp)

  // nu_t = (C_s Delta)^2 |S|, m^2/s, from |S|^2.
  double eddy_viscosity(double strain_rate2) const {
    const double length = smagorinsky * filter_width;
    return length * length * std::sqrt(strain_rate2);
  }
  // k = (2/3) C_I Delta^2 |S|^2, m^2/s^2: the isotropic part tau_iso / rho = -k I.
  double isotropic(double strain_rate2) const { return 2.0 / 3.0 * blin * filter_width * filter_width * strain_rate2; }
};

// S = (grad v + grad v^T) / 2 and |S|^2 = 2 S:S.
template <int Dim>
struct StrainRate {
  Mat<Dim> S;
  double norm2;

  explicit StrainRate(const Mat<Dim>& velocity_gradient)
      : S(0.5 * (velocity_gradient + velocity_gradient.transpose())), norm2(2.0 * S.squaredNorm()) {}
};

struct LaminarSpsViscosity {
  static constexpr const char* name = "laminar (Lo & Shao) + SPS";
  LaminarViscosity laminar;
  SpsConstants sps;
};

// The viscous force as the divergence of a stress built from the velocity gradient:
//   tau/rho = 2 (nu0 + nu_t) S - (2/3) C_I Delta^2 |S|^2 I,
//   sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab,
// laminar (C_s = C_I = 0) or laminar + SPS. With the Bonet-Lok corrected gradient a rigid
// rotation has S = 0 exactly, so it feels no viscous force and keeps its angular momentum;
// the Lo & Shao form, which never forms S, does not have that property.
struct StressViscosity {
  static constexpr const char* name = "laminar (stress form) + SPS";
  double kinematic_viscosity;  // nu0, m^2/s
  SpsConstants sps;            // zero constants: laminar only
};

// Pass: tau/rho of every fluid particle from its velocity gradient (zero for walls), with
// the laminar viscosity `laminar_viscosity` in the stress (0 when the laminar term is
// computed in the Lo & Shao form).
template <int Dim>
void viscous_stress(double laminar_viscosity, const SpsConstants& c, std::span<const Kind> kind,
                    std::span<const Mat<Dim>> velocity_gradient, std::span<Mat<Dim>> stress_over_density) {
  const auto n = static_cast<std::int64_t>(kind.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    if (kind[a] != Kind::fluid) {
      stress_over_density[a].setZero();
      continue;
    }
    const StrainRate<Dim> strain(velocity_gradient[a]);
    stress_over_density[a] = 2.0 * (laminar_viscosity + c.eddy_viscosity(strain.norm2)) * strain.S -
                             c.isotropic(strain.norm2) * Mat<Dim>::Identity();
  }
}

}  // namespace impulse::fluid
