#pragma once
// Verlet scheme of SPHysics and DualSPHysics (Monaghan 1989 form), one rate evaluation a step:
//   v^{n+1}   = v^{n-1} + 2 dt a^n,   rho^{n+1} = rho^{n-1} + 2 dt D^n,
//   x^{n+1}   = x^n + dt v^n + dt^2/2 a^n,
// with a forward Euler step every `euler_every` steps (and at the first) to keep the two
// interleaved solutions from drifting apart.
#include <cstdint>
#include <span>
#include <vector>

#include "impulse/integrators/snapshot.hpp"

namespace impulse::integrators {

template <int Dim>
class Verlet {
 public:
  static constexpr const char* name = "Verlet";

  explicit Verlet(int euler_every = 40) : euler_every_(euler_every) {}

  // `start` holds phi^n (saved before this call); phi^{n-1} is kept from the previous step.
  void advance(const Snapshot<Dim>& start, std::span<const Kind> kind,
               std::span<const double> density_rate, std::span<const Vec<Dim>> acceleration,
               double dt, std::span<Vec<Dim>> position, std::span<Vec<Dim>> velocity,
               std::span<double> density) {
    const bool euler = previous_velocity_.size() != position.size() || steps_ % euler_every_ == 0;
    if (euler) {
      previous_velocity_ = start.velocity;
      previous_density_ = start.density;
    }
    const double lag = euler ? dt : 2.0 * dt;  // distance in time from phi^{n-1} (or phi^n)
    const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      density[i] = previous_density_[i] + lag * density_rate[i];
      previous_density_[i] = start.density[i];
      if (kind[i] != Kind::fluid) continue;
      position[i] = start.position[i] + dt * start.velocity[i] + 0.5 * dt * dt * acceleration[i];
      velocity[i] = previous_velocity_[i] + lag * acceleration[i];
      previous_velocity_[i] = start.velocity[i];
    }
    ++steps_;
  }

  // What a checkpoint keeps: the step count and phi^{n-1}.
  struct State {
    std::int64_t steps = 0;
    std::vector<Vec<Dim>> previous_velocity;
    std::vector<double> previous_density;
  };
  State state() const { return {steps_, previous_velocity_, previous_density_}; }
  void restore(State s) {
    steps_ = s.steps;
    previous_velocity_ = std::move(s.previous_velocity);
    previous_density_ = std::move(s.previous_density);
  }

  // Keeps phi^{n-1} with its particles when they are reordered or removed.
  void permute(std::span<const std::uint32_t> order) {
    if (previous_velocity_.empty()) return;
    ParticleSet<Dim>::apply(previous_velocity_, order);
    ParticleSet<Dim>::apply(previous_density_, order);
  }

 private:
  int euler_every_;
  std::int64_t steps_ = 0;
  std::vector<Vec<Dim>> previous_velocity_;
  std::vector<double> previous_density_;
};

}  // namespace impulse::integrators
