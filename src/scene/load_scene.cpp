#include "impulse/scene/load_scene.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "impulse/scene/geometry.hpp"
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/lattice.hpp"
#include "impulse/scene/load_bodies.hpp"
#include "impulse/scene/load_numerics.hpp"
#include "impulse/scene/load_output.hpp"
#include "impulse/scene/load_viscosity.hpp"
#include "impulse/scene/options.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse {

using nlohmann::json;
using scene::describe;
using scene::JsonObject;
using scene::read_box;
using scene::read_constants;
using scene::read_formula;

namespace {

// "[ax, ay]" in 2D, "[ax, ay, az]" in 3D: how a message writes a vector the scene gives.
template <int Dim>
std::string vector_form(const std::string& a, const std::string& b, const std::string& c) {
  return Dim == 2 ? "[" + a + ", " + b + "]" : "[" + a + ", " + b + ", " + c + "]";
}

template <int Dim>
void read_fluid_properties(JsonObject& root, Settings<Dim>& s) {
  // y is up by default, in 3D as in 2D.
  Vec<Dim> down = Vec<Dim>::Zero();
  down[1] = -9.81;
  s.gravity =
      root.has("gravity") ? scene::as_vector<Dim>(root.at("gravity"), root.path_of("gravity"), root.file()) : down;
  if (root.has("body_force")) {
    JsonObject o = root.object("body_force");
    std::map<std::string, double> constants;
    if (o.has("constants")) constants = read_constants(o.object("constants"));
    const json& components = o.at("acceleration");
    if (!components.is_array() || components.size() != Dim)
      throw InputError(s.file, o.path_of("acceleration"),
                       "expected " + vector_form<Dim>("ax", "ay", "az") + ", each a formula of " +
                           scene::names_of(scene::coordinate_names<Dim>()) + ", found " + describe(components));
    for (int d = 0; d < Dim; ++d)
      s.body_force[d] =
          read_formula(components[static_cast<std::size_t>(d)], o.path_of("acceleration") + "/" + std::to_string(d),
                       s.file, constants, scene::coordinate_names<Dim>());
    o.finish();
  }
  JsonObject props = root.object("fluid_properties");
  s.reference_density = props.positive("density", 1000.0);
  s.gamma = props.positive("gamma", 7.0);
  s.background_pressure = props.number("background_pressure", 0.0);
  if (s.background_pressure < 0.0)
    props.fail("background_pressure",
               "expected a pressure >= 0 Pa, found " + describe(props.at("background_pressure")));
  const json& c = props.at("sound_speed");
  if (c.is_number()) {
    s.sound_speed = props.positive("sound_speed");
  } else {
    JsonObject rule = props.object("sound_speed");
    const double factor = rule.positive("times_sqrt_g_depth");
    const double depth = rule.positive("depth");
    rule.finish();
    const double g = s.gravity.norm();
    if (g == 0.0) rule.fail("times_sqrt_g_depth", "needs non-zero gravity; give the sound speed in m/s instead");
    s.sound_speed = factor * std::sqrt(g * depth);
  }
  props.finish();
}

// [u, v] (3D: [u, v, w]) with each component a number or a formula of the position (m/s).
template <int Dim>
void read_velocity(const json& value, const std::string& path, const std::string& file,
                   const std::map<std::string, double>& constants, FluidRegion<Dim>& region) {
  if (!value.is_array() || value.size() != Dim)
    throw InputError(file, path,
                     "expected " + vector_form<Dim>("u", "v", "w") + ", each a number or a formula of " +
                         scene::names_of(scene::coordinate_names<Dim>()) + ", found " + describe(value));
  for (int d = 0; d < Dim; ++d) {
    const json& c = value[static_cast<std::size_t>(d)];
    const std::string at = path + "/" + std::to_string(d);
    if (c.is_number())
      region.velocity[d] = scene::as_number(c, at, file);
    else
      region.velocity_formula[d] = read_formula(c, at, file, constants, scene::coordinate_names<Dim>());
  }
}

// A closed surface (3D) within the domain: its bounding box is.
template <int Dim>
void check_inside_domain(const Settings<Dim>& s, const geometry::ClosedSurface& surface, const std::string& path,
                         const std::string& what) {
  if constexpr (Dim == 3)
    if (!s.domain.contains(surface.lower()) || !s.domain.contains(surface.upper()))
      throw InputError(s.file, path,
                       what + " lies (partly) outside the domain: its bounding box is " +
                           scene::coordinates<3>(surface.lower()) + " to " + scene::coordinates<3>(surface.upper()));
}

// Regions: boxes, circles (3D: spheres), polygons (2D) and closed surfaces (3D).
template <int Dim>
void read_fluid(JsonObject& root, Settings<Dim>& s) {
  const std::string round = Dim == 2 ? "circle" : "sphere";
  const json& list = root.at("fluid");
  const std::string path = root.path_of("fluid");
  if (!list.is_array() || list.empty())
    throw InputError(s.file, path, "expected a non-empty array of fluid regions, found " + describe(list));
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonObject o(list[k], path + "/" + std::to_string(k), s.file);
    FluidRegion<Dim> region;
    region.json_path = o.path();
    const bool polygon = Dim == 2 && o.has("polygon");
    const int surfaces = Dim == 3 ? int(o.has("stl")) + int(o.has("prism")) : 0;
    if (int(o.has("box")) + int(polygon) + int(o.has(round)) + surfaces != 1)
      throw InputError(
          s.file, o.path(),
          Dim == 2 ? "expected exactly one of \"box\", \"circle\" or \"polygon\", found " + describe(list[k])
                   : "expected exactly one of \"box\", \"sphere\", \"stl\" or \"prism\", found " + describe(list[k]));
    if (surfaces) {
      region.surface = scene::read_closed_surface(o);
      check_inside_domain<Dim>(s, *region.surface, o.path_of(scene::surface_key(o)), "fluid region");
    } else if (o.has(round)) {
      JsonObject c = o.object(round);
      region.circle =
          Circle<Dim>{scene::as_vector<Dim>(c.at("center"), c.path_of("center"), s.file), c.positive("radius")};
      c.finish();
      const Vec<Dim> r = Vec<Dim>::Constant(region.circle->radius);
      if (!s.domain.contains(region.circle->center - r) || !s.domain.contains(region.circle->center + r))
        throw InputError(s.file, o.path_of(round), "fluid region lies (partly) outside the domain");
    } else if (o.has("box")) {
      region.box = read_box<Dim>(o, "box");
      if (!s.domain.contains(region.box->min) || !s.domain.contains(region.box->max))
        throw InputError(s.file, o.path_of("box"), "fluid region lies (partly) outside the domain");
    } else if constexpr (Dim == 2) {
      region.polygon = scene::as_points<Dim>(o.at("polygon"), o.path_of("polygon"), s.file, 3);
      for (std::size_t v = 0; v < region.polygon.size(); ++v)
        if (!s.domain.contains(region.polygon[v]))
          throw InputError(s.file, o.path_of("polygon") + "/" + std::to_string(v), "vertex lies outside the domain");
      if (scene::polygon_self_intersects(region.polygon))
        throw InputError(s.file, o.path_of("polygon"), "polygon intersects itself");
    }
    std::map<std::string, double> constants;
    if (o.has("constants")) constants = read_constants(o.object("constants"));
    if (o.has("velocity")) read_velocity(o.at("velocity"), o.path_of("velocity"), s.file, constants, region);
    if (o.has("pressure"))
      region.pressure_formula = read_formula(o, "pressure", constants, scene::coordinate_names<Dim>());
    o.finish();
    s.fluid.push_back(std::move(region));
  }
}

// Tanks (a floor at the lowest y and side walls, open at the top), boxes (solid blocks), polylines
// (2D) and solids bounded by closed surfaces (3D). Along a periodic axis a tank has no side walls
// and spans the domain, so its floor closes on itself.
template <int Dim>
void read_walls(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("walls")) return;
  const json& list = root.at("walls");
  const std::string path = root.path_of("walls");
  if (!list.is_array()) throw InputError(s.file, path, "expected an array of walls, found " + describe(list));
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonObject o(list[k], path + "/" + std::to_string(k), s.file);
    WallSpec<Dim> wall;
    wall.json_path = o.path();
    const bool polyline = Dim == 2 && o.has("polyline");
    const int surfaces = Dim == 3 ? int(o.has("stl")) + int(o.has("prism")) : 0;
    if (int(o.has("tank")) + int(o.has("box")) + int(polyline) + surfaces != 1)
      throw InputError(
          s.file, o.path(),
          Dim == 2 ? "expected exactly one of \"tank\", \"box\" or \"polyline\", found " + describe(list[k])
                   : "expected exactly one of \"tank\", \"box\", \"stl\" or \"prism\", found " + describe(list[k]));
    if (o.has("box")) wall.block = read_box<Dim>(o, "box");
    if (surfaces) wall.solid = scene::read_closed_surface(o);
    if (o.has("tank")) {
      wall.tank = read_box<Dim>(o, "tank");
      if (s.periodic[1])
        throw InputError(s.file, o.path_of("tank"), "a tank has a floor across y, which cannot be periodic");
      for (int d = 0; d < Dim; ++d) {
        const double tolerance = 1e-9 * s.particle_spacing;
        const bool spans = std::abs(wall.tank->min[d] - s.domain.min[d]) <= tolerance &&
                           std::abs(wall.tank->max[d] - s.domain.max[d]) <= tolerance;
        if (s.periodic[d] && !spans)
          throw InputError(s.file, o.path_of("tank"),
                           std::string("along the periodic axis ") + "xyz"[d] +
                               " a tank has no side walls and must span the domain (" +
                               std::to_string(s.domain.min[d]) + " to " + std::to_string(s.domain.max[d]) +
                               " m), found " + std::to_string(wall.tank->min[d]) + " to " +
                               std::to_string(wall.tank->max[d]) + " m");
      }
    } else if constexpr (Dim == 2) {
      if (!wall.block) wall.polyline = scene::as_points<Dim>(o.at("polyline"), o.path_of("polyline"), s.file, 2);
      wall.solid_on_right = scene::read_option(o, options::solid_side);
    }
    wall.layers = o.integer("layers", 3, 1, 10);
    o.finish();
    s.walls.push_back(std::move(wall));
  }
}

}  // namespace

int scene_dimension(const json& scene, const std::string& file) {
  if (!scene.is_object()) throw InputError(file, "", "expected a JSON object, found " + describe(scene));
  const json& value = scene.value("dimension", json(2));
  if (value != json(2) && value != json(3))
    throw InputError(file, "/dimension", "expected 2 or 3, found " + describe(value));
  return value.get<int>();
}

template <int Dim>
Settings<Dim> parse_scene(const json& scene, const std::string& file) {
  if (const int dimension = scene_dimension(scene, file); dimension != Dim)
    throw InputError(file, "/dimension",
                     "expected a " + std::to_string(Dim) + "D scene here, found " + std::to_string(dimension));
  Settings<Dim> s;
  s.file = file;
  JsonObject root(scene, "", file);
  s.name = root.string("name", "scene");
  s.description = root.string("description", "");
  root.has("dimension");  // read above
  s.domain = read_box<Dim>(root, "domain");
  scene::read_kernel(root, s);
  scene::read_limits(root, s);
  scene::read_periodic(root, s);
  read_fluid_properties(root, s);
  scene::read_viscosity(root, s);
  scene::read_density_filter(root, s);
  scene::read_time(root, s);
  read_fluid(root, s);
  read_walls(root, s);
  scene::read_boundary_pressure(root, s);
  scene::read_bodies(root, s);
  scene::read_output(root, s);
  scene::read_particle_shifting(root, s);
  root.finish();

  // Whole-scene checks. First a bound on how many particles the lattice could make, before
  // making them: a typo in dp must be an error, not an exhausted machine.
  constexpr double particle_limit = 2e8;
  const Vec<Dim> extent = s.domain.max - s.domain.min;
  const double dp = s.particle_spacing;
  if (extent.prod() / std::pow(dp, Dim) > particle_limit)
    throw InputError(file, "/particle_spacing",
                     "the domain would hold more than 2e8 fluid particles at particle_spacing = " +
                         scene.at("particle_spacing").dump() + " m");
  double wall_particles = 0.0;  // layers x the area of every face of a tank, and polyline lengths
  for (const auto& w : s.walls) {
    for (const auto& box : {w.tank, w.block}) {
      if (!box) continue;
      const Vec<Dim> outer = (box->max - box->min).array() + 2.0 * w.layers * dp;
      for (int d = 0; d < Dim; ++d) wall_particles += 2.0 * w.layers * outer.prod() / outer[d] / std::pow(dp, Dim - 1);
    }
    for (std::size_t k = 0; k + 1 < w.polyline.size(); ++k)
      wall_particles += w.layers * (w.polyline[k + 1] - w.polyline[k]).norm() / dp;
  }
  if (wall_particles > particle_limit)
    throw InputError(file, "/walls", "the walls would hold more than 2e8 particles at this particle_spacing");
  // Single precision covers the viscous terms that need only the pair (fluid/vector_rates.hpp).
  const bool laminar = s.viscosity == fluid::ViscosityModel::laminar;
  const bool pair_only_viscosity =
      s.viscosity == fluid::ViscosityModel::artificial ||
      (laminar && (s.laminar_form == fluid::LaminarForm::central ||
                   (s.laminar_form == fluid::LaminarForm::lo_shao && s.correction == fluid::CorrectionMode::none)));
  if (s.single_precision_pairs && !pair_only_viscosity)
    throw InputError(file, "/limits/pair_precision",
                     "\"single\" covers artificial viscosity and the laminar model in the \"central\" form or the "
                     "uncorrected \"lo_shao\" form, found viscosity \"" +
                         std::string(options::viscosity_model.key_of(s.viscosity)) + "\", laminar_form \"" +
                         std::string(options::laminar_form.key_of(s.laminar_form)) + "\", correction \"" +
                         std::string(options::correction.key_of(s.correction)) + "\"");
  if (!scene::any_fluid_point(s, scene::wall_points(s)))
    throw InputError(
        file, "/fluid",
        "no fluid particle fits on the lattice at particle_spacing = " + scene.at("particle_spacing").dump() + " m");
  return s;
}

void apply_override(json& scene, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || assignment.empty() || assignment[0] != '/')
    throw InputError(file, "", "--set expects /json/pointer=value, found \"" + assignment + "\"");
  const std::string pointer = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  json value = json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;  // not JSON: take it as a string
  try {
    const json::json_pointer ptr(pointer);
    if (!scene.contains(ptr.parent_pointer()))
      throw InputError(file, pointer, "--set: the parent of this path does not exist in the scene");
    scene[ptr] = value;
  } catch (const json::exception& e) {
    throw InputError(file, pointer, std::string("--set: not a usable JSON pointer (") + e.what() + ")");
  }
}

json read_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  json scene;
  try {
    scene = json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw InputError(path, "", std::string("not valid JSON: ") + e.what());
  }
  for (const auto& o : overrides) apply_override(scene, o, path);
  return scene;
}

template <int Dim>
Settings<Dim> load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene<Dim>(read_scene_file(path, overrides), path);
}

AnySettings load_any_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const json scene = read_scene_file(path, overrides);
  if (scene_dimension(scene, path) == 3) return parse_scene<3>(scene, path);
  return parse_scene<2>(scene, path);
}

template Settings<2> parse_scene<2>(const json&, const std::string&);
template Settings<3> parse_scene<3>(const json&, const std::string&);
template Settings<2> load_scene<2>(const std::string&, const std::vector<std::string>&);
template Settings<3> load_scene<3>(const std::string&, const std::vector<std::string>&);

}  // namespace impulse
