#pragma once
// Whole-system quantities of the fluid: energies, linear and angular momentum, extremes.
// Sums run in particle-id order, serially, so they do not depend on the thread count or on
// the order the neighbour search sorted the particles into.
#include <cstddef>
#include <type_traits>

#include "impulse/particles.hpp"

namespace impulse::diagnostics {

// Angular momentum: its z component in 2D, the vector in 3D.
template <int Dim>
using AngularMomentum = Axial<Dim>;

template <int Dim>
struct Conservation {
  std::size_t fluid_particles = 0;
  double kinetic_energy = 0.0;                                // J (J/m in 2D)
  double potential_energy = 0.0;                              // J, -sum m g.x (zero at the origin)
  Vec<Dim> momentum = Vec<Dim>::Zero();                       // kg m/s
  AngularMomentum<Dim> angular_momentum = zero_axial<Dim>();  // kg m^2/s, about the origin
  // kg m^2/s, about the fluid's centre of mass
  AngularMomentum<Dim> angular_momentum_about_centre = zero_axial<Dim>();
  Vec<Dim> centre_of_mass = Vec<Dim>::Zero();  // m
  double max_speed = 0.0;                      // m/s
  double max_density_deviation = 0.0;          // max |rho/rho0 - 1|
};

template <int Dim>
// (gravity is not deduced: Vec<Dim>::Zero() passes as it is.)
Conservation<Dim> measure_fluid(const ParticleSet<Dim>& particles, const std::type_identity_t<Vec<Dim>>& gravity,
                                double reference_density);

}  // namespace impulse::diagnostics
