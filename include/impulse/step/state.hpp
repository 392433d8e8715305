#pragma once
// Everything a step reads and writes: the particles (with the registry of their fields), the
// neighbour list, the start-of-step snapshot, the rigid bodies, the clocks, and the scratch
// arrays that some options need (empty unless a stage of the scene sizes them).
#include <cstdint>
#include <memory>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/bodies/bullet_world.hpp"
#include "impulse/fluid/isotropic_weights.hpp"
#include "impulse/integrators/snapshot.hpp"
#include "impulse/neighbours/neighbour_list.hpp"
#include "impulse/particles.hpp"

namespace impulse {

// Per-particle arrays that a stage computes and a later stage of the same step reads; never
// carried from one step to the next, so never reordered or checkpointed.
template <int Dim>
struct Scratch {
  std::vector<Vec<Dim>> viscous_velocity;              // mirrored walls: the velocity the viscous terms see
  std::vector<Vec<Dim>> boundary_acceleration;         // extrapolated boundary pressure with bodies
  std::vector<Mat<Dim>> correction_matrices;           // L_a, with a Bonet-Lok correction
  std::vector<Mat<Dim>> velocity_gradient;             // SPS, the stress form, vorticity output
  std::vector<Mat<Dim>> viscous_stress;                // tau/rho, SPS and the stress form
  std::vector<double> eddy_viscosity;                  // nu_t, the central form with SPS
  std::vector<double> sps_isotropic;                   // k = (2/3) C_I Delta^2 |S|^2, likewise
  std::vector<fluid::Quartic<Dim>> isotropic_weights;  // A_a, the central form's pair weights
  std::vector<Vec<Dim>> shift;                         // particle shifting
  std::vector<double> filtered_density;                // the Shepard filter's result
  std::vector<double> formula_arguments;               // x, y (, z) for the body-force formulas
};

template <int Dim>
struct State {
  ParticleSet<Dim> particles;
  NeighbourList<Dim> neighbours;
  Snapshot<Dim> step_start;
  Scratch<Dim> scratch;
  std::vector<bodies::Body<Dim>> bodies;             // in scene order
  std::unique_ptr<bodies::BulletWorld<Dim>> bullet;  // only when a body is coupled

  double time = 0.0;     // s
  double dt = 0.0;       // s, the step being taken
  double last_dt = 0.0;  // s, the last step taken
  std::int64_t steps = 0;
  std::int64_t removed = 0;
  std::int64_t rate_evaluations = 0;
  std::int64_t correction_fallbacks = 0;  // of the last rate evaluation
  // Kick-drift-kick: the rates of the last step's end are those of this step's start, unless
  // something changed the particles since (filter, shifting, a restart).
  bool rates_current = false;
};

}  // namespace impulse
