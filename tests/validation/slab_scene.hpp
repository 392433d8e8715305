#pragma once
// A 2D scene as a 3D slab: extruded along z by `thickness` and periodic along z, so that the
// slab and the plane are the same flow (the strongest check of the 3D code: kernel sums,
// neighbour list, periodic wrap, and bodies as infinite prisms that move as 2D ones do).
// Boxes gain [0, thickness] along z, circles become z-cylinders spanning the slab, vectors a
// zero z, and coupled bodies the "xy_plane" constraint (what a 2D body is). The output block
// keeps its directory and interval only (its 2D gauges and grids have no 3D meaning here).
#include <nlohmann/json.hpp>

namespace impulse::validation {

inline nlohmann::json extruded(nlohmann::json scene, double thickness) {
  scene["dimension"] = 3;
  auto extend = [&](nlohmann::json& box) {
    box["min"].push_back(0.0);
    box["max"].push_back(thickness);
  };
  extend(scene["domain"]);
  for (auto& region : scene["fluid"]) extend(region["box"]);
  for (auto& wall : scene["walls"]) extend(wall["tank"]);
  scene["gravity"].push_back(0.0);
  scene["periodic"] = {"z"};
  if (scene.contains("bodies"))
    for (auto& body : scene["bodies"]) {
      if (body.contains("box")) extend(body["box"]);
      if (body.contains("circle")) {
        const nlohmann::json circle = body["circle"];
        body.erase("circle");
        body["cylinder"] = {{"center", {circle["center"][0], circle["center"][1], 0.5 * thickness}},
                            {"radius", circle["radius"]},
                            {"length", thickness}};
      }
      auto& motion = body["motion"];
      if (motion.contains("velocity")) motion["velocity"].push_back(0.0);
      if (motion.value("type", "") == "coupled") motion["constraint"] = "xy_plane";
    }
  if (scene.contains("output")) {
    nlohmann::json kept = nlohmann::json::object();
    for (const char* key : {"directory", "interval"})
      if (scene["output"].contains(key)) kept[key] = scene["output"][key];
    scene["output"] = kept;
  }
  return scene;
}

}  // namespace impulse::validation
