#pragma once
// The Bullet world of a scene, only when a body is coupled: the walls become static slabs,
// coupled bodies dynamic bodies (prisms in 2D) (src/bodies/bullet_setup.cpp).
#include <memory>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/bodies/bullet_world.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::bodies {

// Null without a coupled body; sets each coupled body's bullet_index. Throws InputError for a
// coupled body that starts inside a wall's or another body's contact surface.
template <int Dim>
std::unique_ptr<BulletWorld<Dim>> make_bullet_world(const Settings<Dim>& settings, std::vector<Body<Dim>>& bodies);

}  // namespace impulse::bodies
