#pragma once
// Kick-drift-kick leapfrog with the density as a drift variable (the symplectic splitting of
// Adami, Hu & Adams 2013 and of SPHinXsys's acoustic step), one momentum and one continuity
// sweep a step:
//   v^{n+1/2} = v^n + dt/2 a^n,          x^{n+1/2} = x^n + dt/2 v^{n+1/2},
//   rho^{n+1} = rho^n + dt D(x^{n+1/2}, v^{n+1/2}),
//   x^{n+1}   = x^{n+1/2} + dt/2 v^{n+1/2},
//   a^{n+1}   = a(x^{n+1}, v^{n+1/2}, rho^{n+1}),   v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}.
// a^{n+1} serves the next step's first kick, so a step costs one momentum sweep and one
// (lighter) continuity sweep. For the linear acoustic oscillator the scheme is stable up to
// omega dt = 2, twice the limit of the Verlet scheme's omega dt = 1, and it neither damps nor
// amplifies (the predictor-corrector amplifies slightly at every omega dt and relies on
// the viscosity's damping).
#include <cstdint>
#include <span>

#include "impulse/particles.hpp"

namespace impulse::integrators {

struct KickDriftKick {
  static constexpr const char* name = "kick-drift-kick";

  // v += dt/2 a, then x += dt/2 v (fluid only).
  template <int Dim>
  static void kick_and_drift(std::span<const Kind> kind, std::span<const Vec<Dim>> acceleration, double dt,
                             std::span<Vec<Dim>> position, std::span<Vec<Dim>> velocity) {
    const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      if (kind[i] != Kind::fluid) continue;
      velocity[i] += 0.5 * dt * acceleration[i];
      position[i] += 0.5 * dt * velocity[i];
    }
  }

  // rho += dt D (every particle: dynamic boundary particles integrate their density too), then
  // x += dt/2 v (fluid only).
  template <int Dim>
  static void density_and_drift(std::span<const Kind> kind, std::span<const double> density_rate, double dt,
                                std::span<double> density, std::span<Vec<Dim>> position,
                                std::span<const Vec<Dim>> velocity) {
    const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      density[i] += dt * density_rate[i];
      if (kind[i] == Kind::fluid) position[i] += 0.5 * dt * velocity[i];
    }
  }

  // v += dt/2 a (fluid only).
  template <int Dim>
  static void kick(std::span<const Kind> kind, std::span<const Vec<Dim>> acceleration, double dt,
                   std::span<Vec<Dim>> velocity) {
    const auto n = static_cast<std::int64_t>(velocity.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      if (kind[i] == Kind::fluid) velocity[i] += 0.5 * dt * acceleration[i];
  }
};

}  // namespace impulse::integrators
