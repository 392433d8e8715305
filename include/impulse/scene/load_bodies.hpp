#pragma once
// The "bodies" part of a scene: shapes and motion laws, validated.
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

void read_bodies(JsonObject& root, Settings<2>& settings);

}  // namespace impulse::scene
