#pragma once
// The "viscosity" part of a scene: the model, its constants and the kernel-gradient correction.
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

// After read_kernel: the SPS filter width defaults to the particle spacing.
template <int Dim>
void read_viscosity(JsonObject& root, Settings<Dim>& settings);

}  // namespace impulse::scene
