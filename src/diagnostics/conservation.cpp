#include "impulse/diagnostics/conservation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace impulse::diagnostics {

Conservation<2> measure_fluid(const ParticleSet<2>& p, const Vec<2>& gravity, double rho0) {
  std::vector<std::size_t> by_id(p.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  Conservation<2> c;
  double total_mass = 0.0;
  for (std::size_t i : by_id) {
    if (p.kind[i] != Kind::fluid) continue;
    const double m = p.mass[i];
    const Vec<2>& x = p.position[i];
    const Vec<2>& v = p.velocity[i];
    ++c.fluid_particles;
    c.kinetic_energy += 0.5 * m * v.squaredNorm();
    c.potential_energy -= m * gravity.dot(x);
    c.momentum += m * v;
    c.angular_momentum += m * (x.x() * v.y() - x.y() * v.x());
    c.max_speed = std::max(c.max_speed, v.norm());
    c.max_density_deviation = std::max(c.max_density_deviation, std::abs(p.density[i] / rho0 - 1.0));
    c.centre_of_mass += m * x;
    total_mass += m;
  }
  if (total_mass > 0.0) c.centre_of_mass /= total_mass;
  // L about the centre of mass: L_origin - x_c x P (P the total momentum).
  c.angular_momentum_about_centre =
      c.angular_momentum - (c.centre_of_mass.x() * c.momentum.y() - c.centre_of_mass.y() * c.momentum.x());
  return c;
}

}  // namespace impulse::diagnostics
