#pragma once
// The "bodies" part of a scene: shapes and motion laws, validated.
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

template <int Dim>
void read_bodies(JsonObject& root, Settings<Dim>& settings);

}  // namespace impulse::scene
