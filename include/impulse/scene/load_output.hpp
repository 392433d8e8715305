#pragma once
// The "output" part of a scene: frames, their fields and compression, and the measurements.
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

// After the domain and the particle spacing, which give its defaults.
template <int Dim>
void read_output(JsonObject& root, Settings<Dim>& settings);

}  // namespace impulse::scene
