#pragma once
// The parts of a scene that choose the discretisation: kernel and smoothing length, limits,
// periodic axes, density filter and diffusion, time integration, boundary pressure, shifting.
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

template <int Dim>
void read_kernel(JsonObject& root, Settings<Dim>& settings);
template <int Dim>
void read_limits(JsonObject& root, Settings<Dim>& settings);
// After read_kernel and read_limits: a period must span a few neighbour reaches.
template <int Dim>
void read_periodic(JsonObject& root, Settings<Dim>& settings);
template <int Dim>
void read_density_filter(JsonObject& root, Settings<Dim>& settings);
template <int Dim>
void read_time(JsonObject& root, Settings<Dim>& settings);
template <int Dim>
void read_boundary_pressure(JsonObject& root, Settings<Dim>& settings);
template <int Dim>
void read_particle_shifting(JsonObject& root, Settings<Dim>& settings);

}  // namespace impulse::scene
