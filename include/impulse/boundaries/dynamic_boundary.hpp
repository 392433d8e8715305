#pragma once
// Dynamic boundary particles (Dalrymple & Knio 2000; Crespo et al. 2007; ERRATA item 7):
// wall particles carry density from the continuity equation and pressure from the equation of
// state, but do not move. Their density is kept at or above rho0: a wall that drops below
// rho0 would pull fluid onto it with negative pressure.
#include <algorithm>
#include <cstdint>
#include <span>

#include "impulse/particles.hpp"

namespace impulse::boundaries {

inline void clamp_wall_density(std::span<const Kind> kind, double reference_density,
                               std::span<double> density) {
  const auto n = static_cast<std::int64_t>(density.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (kind[i] != Kind::fluid) density[i] = std::max(density[i], reference_density);
}

}  // namespace impulse::boundaries
