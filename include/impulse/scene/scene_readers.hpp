#pragma once
// Readers shared by the parts of the scene loader: boxes, named constants, formulas, options.
#include <map>
#include <string>
#include <vector>

#include "impulse/geometry/closed_surface.hpp"
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/options.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::scene {

// {"min": [x, y], "max": [x, y]} (in 3D [x, y, z]) with max > min.
template <int Dim>
Box<Dim> read_box(JsonObject& parent, const std::string& key);

// A closed surface from an STL file: "stl": "path" or "stl": {"file": "path", "scale": s,
// "translate": [x, y, z]} (the vertices scaled about the origin, then moved; defaults 1 and 0).
// A relative path is relative to the scene file. Unreadable files and meshes that are not the
// closed, outward surface of a solid are input errors naming the STL file.
geometry::SharedSurface read_stl_surface(JsonObject& parent, const std::string& key);
// A 2D polygon extruded along z: "prism": {"polygon": [[x, y], ...], "z": [z0, z1]} (m; the polygon
// simple, either way round).
geometry::SharedSurface read_prism_surface(JsonObject& parent, const std::string& key);
// The closed surface of a 3D wall, fluid region or body: its "stl" or its "prism" (whichever it
// has; surface_key names it, for messages).
geometry::SharedSurface read_closed_surface(JsonObject& o);
std::string surface_key(JsonObject& o);

// {"name": number, ...}: constants a formula may use.
std::map<std::string, double> read_constants(JsonObject c);

// [number, ...]
std::vector<double> read_numbers(const json& value, const std::string& path, const std::string& file);
// [t0, t1, ...] with 0 <= t0 < t1 < ...
std::vector<double> read_ascending_times(JsonObject& o, const std::string& key);

// A number or a formula string of `variables` (checked now: a bad formula fails at load).
// coordinate_names<Dim>() are a position's: x, y (and z).
SharedExpression read_formula(const json& value, const std::string& path, const std::string& file,
                              const std::map<std::string, double>& constants,
                              const std::vector<std::string>& variables = {"x", "y"});
SharedExpression read_formula(JsonObject& o, const std::string& key, const std::map<std::string, double>& constants,
                              const std::vector<std::string>& variables = {"x", "y"});

// "x and y", "x, y and z": names as a message lists them.
std::string names_of(const std::vector<std::string>& variables);

template <int Dim>
std::vector<std::string> coordinate_names() {
  if constexpr (Dim == 2) return {"x", "y"};
  return {"x", "y", "z"};
}

// The value of `option` (scene/options.hpp) that `o` gives under option.key, or its fallback;
// any other string is an error listing the keys.
template <class Value, std::size_t N>
Value read_option(JsonObject& o, const options::Option<Value, N>& option) {
  const std::string key(option.key);
  return option.find(o.choice(key, option.keys(), std::string(option.key_of(option.fallback))))->value;
}

}  // namespace impulse::scene
