#include "impulse/bodies/bullet_setup.hpp"

#include <algorithm>
#include <cstdio>

#include "impulse/errors.hpp"

namespace impulse::bodies {

// Collision margin 0.1 dp; contact surfaces dp/2 out from the geometric ones (see BulletWorld),
// so a body resting on a wall leaves one row of fluid room between them.
template <int Dim>
std::unique_ptr<BulletWorld<Dim>> make_bullet_world(const Settings<Dim>& settings, std::vector<Body<Dim>>& bodies) {
  bool any_coupled = false;
  for (const auto& body : bodies) any_coupled = any_coupled || body.coupled();
  if (!any_coupled) return nullptr;
  const double dp = settings.particle_spacing;
  auto bullet = std::make_unique<BulletWorld<Dim>>(settings.gravity, 0.1 * dp, 0.5 * dp);
  for (const auto& wall : settings.walls) {
    const double thickness = std::max(0.05, wall.layers * dp);
    std::vector<WallSlab<Dim>> slabs;
    if (wall.tank)
      slabs = tank_slabs<Dim>(wall.tank->min, wall.tank->max, thickness, settings.periodic);
    else if (wall.block)
      slabs = {{0.5 * (wall.block->min + wall.block->max), 0.0, 0.5 * (wall.block->max - wall.block->min)}};
    else if constexpr (Dim == 2)
      slabs = polyline_slabs(wall.polyline, wall.solid_on_right, thickness);
    for (const auto& slab : slabs) bullet->add_static_box(slab.centre, slab.angle, slab.half_size);
    if constexpr (Dim == 3)
      if (wall.solid) bullet->add_static_mesh(wall.solid->mesh());
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (const auto* coupled = std::get_if<Coupled<Dim>>(&bodies[b].motion))
      bodies[b].bullet_index = bullet->add_body(settings.bodies[b].shape, bodies[b].state, *coupled);
  // A coupled body that starts inside a contact surface is thrown out by Bullet at the first
  // step and crushes the fluid around it: refuse it with the room it needs.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].coupled()) continue;
    const double overlap = bullet->deepest_overlap(bodies[b].bullet_index);
    if (overlap > 0.05 * dp) {
      char what[400];
      std::snprintf(what, sizeof what,
                    "body \"%s\" starts %.4g m too close to a wall or another body: coupled bodies touch a spacing "
                    "(dp = %g m) short of walls and of each other (their contact surfaces lie dp/2 out), so "
                    "move it at least %.4g m further away",
                    bodies[b].name.c_str(), overlap, dp, overlap);
      throw InputError(settings.file, "/bodies/" + std::to_string(b), what);
    }
  }
  return bullet;
}

template std::unique_ptr<BulletWorld<2>> make_bullet_world(const Settings<2>&, std::vector<Body<2>>&);
template std::unique_ptr<BulletWorld<3>> make_bullet_world(const Settings<3>&, std::vector<Body<3>>&);

}  // namespace impulse::bodies
