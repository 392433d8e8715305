#pragma once
// The integrated state of every particle at the start of a step: what the predictor-corrector
// steps from, and what a failed step is rolled back to.
#include <vector>

#include "impulse/particles.hpp"

namespace impulse {

template <int Dim>
struct Snapshot {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<double> density;

  void save(const ParticleSet<Dim>& p) {
    position.assign(p.position.begin(), p.position.end());
    velocity.assign(p.velocity.begin(), p.velocity.end());
    density.assign(p.density.begin(), p.density.end());
  }
  void restore(ParticleSet<Dim>& p) const {
    p.position.assign(position.begin(), position.end());
    p.velocity.assign(velocity.begin(), velocity.end());
    p.density.assign(density.begin(), density.end());
  }
};

}  // namespace impulse
