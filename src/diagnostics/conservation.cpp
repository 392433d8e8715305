#include "impulse/diagnostics/conservation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace impulse::diagnostics {

template <int Dim>
Conservation<Dim> measure_fluid(const ParticleSet<Dim>& p, const std::type_identity_t<Vec<Dim>>& gravity, double rho0) {
  std::vector<std::size_t> by_id(p.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  Conservation<Dim> c;
  double total_mass = 0.0;
  for (std::size_t i : by_id) {
    if (p.kind[i] != Kind::fluid) continue;
    const double m = p.mass[i];
    const Vec<Dim>& x = p.position[i];
    const Vec<Dim>& v = p.velocity[i];
    ++c.fluid_particles;
    c.kinetic_energy += 0.5 * m * v.squaredNorm();
    c.potential_energy -= m * gravity.dot(x);
    c.momentum += m * v;
    c.angular_momentum += m * cross<Dim>(x, v);
    c.max_speed = std::max(c.max_speed, v.norm());
    c.max_density_deviation = std::max(c.max_density_deviation, std::abs(p.density[i] / rho0 - 1.0));
    c.centre_of_mass += m * x;
    total_mass += m;
  }
  if (total_mass > 0.0) c.centre_of_mass /= total_mass;
  // L about the centre of mass: L_origin - x_c x P (P the total momentum).
  c.angular_momentum_about_centre = c.angular_momentum - cross<Dim>(c.centre_of_mass, c.momentum);
  return c;
}

template Conservation<2> measure_fluid(const ParticleSet<2>&, const Vec<2>&, double);
template Conservation<3> measure_fluid(const ParticleSet<3>&, const Vec<3>&, double);

}  // namespace impulse::diagnostics
