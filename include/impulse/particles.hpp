#pragma once
// Particle data as structure-of-arrays. Index i refers to the same particle in every array;
// the order changes when particles are sorted by cell (see neighbours/neighbour_list.hpp),
// `id` does not.
#include <cstdint>
#include <span>
#include <vector>

#include "impulse/vector.hpp"

namespace impulse {

enum class Kind : std::uint8_t {
  fluid = 0,
  wall = 1,  // dynamic boundary particle of a fixed wall
  body = 2,  // dynamic boundary particle of a rigid body: moves with it (bodies/body.hpp)
};

inline const char* kind_name(Kind k) { return k == Kind::fluid ? "fluid" : k == Kind::wall ? "wall" : "body"; }

template <int Dim>
struct ParticleSet {
  std::vector<Vec<Dim>> position;      // m
  std::vector<Vec<Dim>> velocity;      // m/s
  std::vector<double> density;         // kg/m^3
  std::vector<double> pressure;        // Pa, from the equation of state
  std::vector<double> sound_speed;     // m/s, from the equation of state
  std::vector<double> mass;            // kg (kg/m per unit depth in 2D)
  std::vector<Kind> kind;
  std::vector<std::int64_t> id;        // stable identity, for output and error messages

  std::size_t size() const { return position.size(); }

  void add(const Vec<Dim>& x, const Vec<Dim>& v, double rho, double m, Kind k) {
    position.push_back(x);
    velocity.push_back(v);
    density.push_back(rho);
    pressure.push_back(0.0);
    sound_speed.push_back(0.0);
    mass.push_back(m);
    kind.push_back(k);
    id.push_back(static_cast<std::int64_t>(id.size()));
  }

  // Reorders every array: new index n holds the particle that was at order[n].
  void permute(std::span<const std::uint32_t> order) {
    apply(position, order);
    apply(velocity, order);
    apply(density, order);
    apply(pressure, order);
    apply(sound_speed, order);
    apply(mass, order);
    apply(kind, order);
    apply(id, order);
  }

  std::size_t count(Kind k) const {
    std::size_t n = 0;
    for (Kind each : kind) n += (each == k);
    return n;
  }

  template <class T>
  static void apply(std::vector<T>& values, std::span<const std::uint32_t> order) {
    std::vector<T> reordered(order.size());
    const auto count = static_cast<std::int64_t>(order.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t n = 0; n < count; ++n) reordered[n] = values[order[n]];
    values.swap(reordered);
  }
};

}  // namespace impulse
