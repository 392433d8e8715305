#include "impulse/scene/load_scene.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "impulse/scene/geometry.hpp"
#include "impulse/scene/json_reader.hpp"
#include "impulse/scene/load_bodies.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse {

using scene::JsonObject;
using scene::describe;
using scene::read_box;
using scene::read_constants;
using scene::read_formula;
using nlohmann::json;

namespace {

constexpr int Dim = 2;

void read_kernel(JsonObject& root, Settings<Dim>& s) {
  const std::string kernel = root.choice("kernel", {"quadratic", "cubic_spline", "wendland_c2"}, "quadratic");
  s.kernel = kernel == "quadratic" ? KernelType::quadratic
             : kernel == "cubic_spline" ? KernelType::cubic_spline
                                        : KernelType::wendland_c2;
  s.particle_spacing = root.positive("particle_spacing");
  s.smoothing_length_ratio = root.positive("smoothing_length_ratio", 1.3);
  if (s.smoothing_length_ratio < 0.9 || s.smoothing_length_ratio > 3.0)
    root.fail("smoothing_length_ratio", "expected h/dp in [0.9, 3], found " + describe(root.at("smoothing_length_ratio")));
}

// "periodic": ["x"] or ["x", "y"]: the period is the domain; it must hold a whole number of
// particle spacings and at least three cells of the kernel reach.
void read_periodic(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("periodic")) return;
  const json& axes = root.at("periodic");
  const std::string path = root.path_of("periodic");
  if (!axes.is_array()) throw InputError(s.file, path, "expected an array of axis names (\"x\", \"y\"), found " + describe(axes));
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string name = axes[k].is_string() ? axes[k].get<std::string>() : "";
    const int d = name == "x" ? 0 : name == "y" ? 1 : -1;
    const std::string at = path + "/" + std::to_string(k);
    if (d < 0) throw InputError(s.file, at, "expected \"x\" or \"y\", found " + describe(axes[k]));
    const double length = s.domain.max[d] - s.domain.min[d];
    const double cells = length / s.particle_spacing;
    if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
      throw InputError(s.file, at, "the domain length along a periodic axis (" + std::to_string(length) +
                                       " m) must be a whole number of particle spacings");
    const double reach = 2.0 * s.smoothing_length() * 1.25;
    if (length < 3.0 * reach)
      throw InputError(s.file, at, "the domain is too short along a periodic axis: it must be at least 3 kernel "
                                   "reaches (" + std::to_string(3.0 * reach) + " m)");
    s.periodic[d] = true;
  }
}

void read_fluid_properties(JsonObject& root, Settings<Dim>& s) {
  s.gravity = root.has("gravity") ? scene::as_vector<Dim>(root.at("gravity"), root.path_of("gravity"), root.file())
                                  : Vec<Dim>(0.0, -9.81);
  if (root.has("body_force")) {
    JsonObject o = root.object("body_force");
    std::map<std::string, double> constants;
    if (o.has("constants")) constants = read_constants(o.object("constants"));
    const json& components = o.at("acceleration");
    if (!components.is_array() || components.size() != Dim)
      throw InputError(s.file, o.path_of("acceleration"), "expected [ax, ay], each a formula of x and y, found " + describe(components));
    for (int d = 0; d < Dim; ++d)
      s.body_force[d] = read_formula(components[static_cast<std::size_t>(d)], o.path_of("acceleration") + "/" + std::to_string(d),
                                     s.file, constants);
    o.finish();
  }
  JsonObject props = root.object("fluid_properties");
  s.reference_density = props.positive("density", 1000.0);
  s.gamma = props.positive("gamma", 7.0);
  s.background_pressure = props.number("background_pressure", 0.0);
  if (s.background_pressure < 0.0)
    props.fail("background_pressure", "expected a pressure >= 0 Pa, found " + describe(props.at("background_pressure")));
  const json& c = props.at("sound_speed");
  if (c.is_number()) {
    s.sound_speed = props.positive("sound_speed");
  } else {
    JsonObject rule = props.object("sound_speed");
    const double factor = rule.positive("times_sqrt_g_depth");
    const double depth = rule.positive("depth");
    rule.finish();
    const double g = s.gravity.norm();
    if (g == 0.0)
      rule.fail("times_sqrt_g_depth", "needs non-zero gravity; give the sound speed in m/s instead");
    s.sound_speed = factor * std::sqrt(g * depth);
  }
  props.finish();
}

void read_viscosity(JsonObject& root, Settings<Dim>& s) {
  s.sps.filter_width = s.particle_spacing;
  if (!root.has("viscosity")) return;
  JsonObject v = root.object("viscosity");
  const std::string model = v.choice("model", {"artificial", "laminar", "laminar_sps"}, "artificial");
  s.viscosity = model == "artificial" ? fluid::ViscosityModel::artificial
                : model == "laminar"  ? fluid::ViscosityModel::laminar
                                      : fluid::ViscosityModel::laminar_sps;
  // Keys that belong to another model are errors too: a setting that does nothing is a trap.
  auto only_for = [&](const std::string& key, bool applies, const std::string& models) {
    if (v.has(key) && !applies) v.fail(key, "applies to the " + models + " model only, not to \"" + model + "\"");
  };
  const bool artificial = s.viscosity == fluid::ViscosityModel::artificial;
  const bool sps = s.viscosity == fluid::ViscosityModel::laminar_sps;
  only_for("alpha", artificial, "\"artificial\"");
  only_for("kinematic_viscosity", !artificial, "\"laminar\" and \"laminar_sps\"");
  only_for("laminar_form", !artificial, "\"laminar\" and \"laminar_sps\"");
  only_for("wall_velocity", !artificial, "\"laminar\" and \"laminar_sps\"");
  s.mirrored_wall_velocity = v.choice("wall_velocity", {"at_rest", "mirrored"}, "at_rest") == "mirrored";
  s.laminar_form = v.choice("laminar_form", {"lo_shao", "stress"}, "lo_shao") == "stress" ? fluid::LaminarForm::stress
                                                                                          : fluid::LaminarForm::lo_shao;
  for (const char* key : {"smagorinsky_constant", "blin_constant", "filter_width"}) only_for(key, sps, "\"laminar_sps\"");
  s.artificial_alpha = v.number("alpha", 0.01);
  if (s.artificial_alpha < 0.0 || s.artificial_alpha > 1.0)
    v.fail("alpha", "expected a number in [0, 1], found " + describe(v.at("alpha")));
  s.kinematic_viscosity = v.positive("kinematic_viscosity", 1e-6);
  s.sps.smagorinsky = v.positive("smagorinsky_constant", 0.12);
  s.sps.blin = v.number("blin_constant", 0.0066);
  if (s.sps.blin < 0.0) v.fail("blin_constant", "expected a number >= 0, found " + describe(v.at("blin_constant")));
  s.sps.filter_width = v.positive("filter_width", s.particle_spacing);

  const std::string correction = v.choice("correction", {"none", "bonet_lok", "bonet_lok_all"}, "none");
  s.correction = correction == "none"        ? fluid::CorrectionMode::none
                 : correction == "bonet_lok" ? fluid::CorrectionMode::viscous
                                             : fluid::CorrectionMode::all;
  if (artificial && s.correction == fluid::CorrectionMode::viscous)
    v.fail("correction", "\"bonet_lok\" corrects the laminar and SPS viscous terms, which the \"artificial\" model "
                         "does not have; use \"bonet_lok_all\" to correct every gradient, or a laminar model");
  only_for("correction_min_reciprocal_condition", s.correction != fluid::CorrectionMode::none,
           "corrected (\"correction\": \"bonet_lok\" or \"bonet_lok_all\")");
  s.correction_min_reciprocal_condition = v.number("correction_min_reciprocal_condition", 0.1);
  if (s.correction_min_reciprocal_condition < 0.0 || s.correction_min_reciprocal_condition >= 1.0)
    v.fail("correction_min_reciprocal_condition",
           "expected a number in [0, 1), found " + describe(v.at("correction_min_reciprocal_condition")));
  v.finish();
}

void read_density_filter(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("density_filter")) return;
  JsonObject f = root.object("density_filter");
  const std::string type = f.choice("type", {"shepard", "none"}, "shepard");
  s.density_filter = type == "shepard" ? DensityFilterType::shepard : DensityFilterType::none;
  s.density_diffusion = f.number("delta_sph", 0.0);
  if (s.density_diffusion < 0.0 || s.density_diffusion > 1.0)
    f.fail("delta_sph", "expected a delta-SPH coefficient in [0, 1], found " + describe(f.at("delta_sph")));
  s.density_diffusion_form = f.choice("delta_sph_form", {"fourtakas", "molteni_colagrossi"}, "fourtakas") == "fourtakas"
                                 ? DensityDiffusionForm::fourtakas
                                 : DensityDiffusionForm::molteni_colagrossi;
  s.density_filter_every = f.integer("every", 30, 1, 1000000);  // kept when off, so --set can toggle
  f.finish();
}

void read_time(JsonObject& root, Settings<Dim>& s) {
  JsonObject t = root.object("time");
  const std::string integrator =
      t.choice("integrator", {"predictor_corrector", "verlet", "kick_drift_kick"}, "predictor_corrector");
  s.integrator = integrator == "verlet"            ? IntegratorType::verlet
                 : integrator == "kick_drift_kick" ? IntegratorType::kick_drift_kick
                                                   : IntegratorType::predictor_corrector;
  s.cfl = t.positive("cfl", 0.2);
  if (s.cfl > 1.0) t.fail("cfl", "expected a CFL number in (0, 1], found " + describe(t.at("cfl")));
  if (t.has("fixed_dt")) s.fixed_time_step = t.positive("fixed_dt");
  if (s.integrator == IntegratorType::verlet) s.verlet_euler_every = t.integer("verlet_euler_every", 40, 1, 1000000);
  s.end_time = t.number("end");
  if (!(s.end_time > 0.0)) t.fail("end", "expected an end time > 0 s, found " + describe(t.at("end")));
  t.finish();
}

// [u, v] with each component a number or a formula of x and y (m/s).
void read_velocity(const json& value, const std::string& path, const std::string& file,
                   const std::map<std::string, double>& constants, FluidRegion<Dim>& region) {
  if (!value.is_array() || value.size() != Dim)
    throw InputError(file, path, "expected [u, v], each a number or a formula of x and y, found " + describe(value));
  for (int d = 0; d < Dim; ++d) {
    const json& c = value[static_cast<std::size_t>(d)];
    const std::string at = path + "/" + std::to_string(d);
    if (c.is_number())
      region.velocity[d] = scene::as_number(c, at, file);
    else
      region.velocity_formula[d] = read_formula(c, at, file, constants);
  }
}

void read_fluid(JsonObject& root, Settings<Dim>& s) {
  const json& list = root.at("fluid");
  const std::string path = root.path_of("fluid");
  if (!list.is_array() || list.empty())
    throw InputError(s.file, path, "expected a non-empty array of fluid regions, found " + describe(list));
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonObject o(list[k], path + "/" + std::to_string(k), s.file);
    FluidRegion<Dim> region;
    region.json_path = o.path();
    if (int(o.has("box")) + int(o.has("polygon")) + int(o.has("circle")) != 1)
      throw InputError(s.file, o.path(),
                       "expected exactly one of \"box\", \"circle\" or \"polygon\", found " + describe(list[k]));
    if (o.has("circle")) {
      JsonObject c = o.object("circle");
      region.circle = Circle<Dim>{scene::as_vector<Dim>(c.at("center"), c.path_of("center"), s.file), c.positive("radius")};
      c.finish();
      const Vec<Dim> r = Vec<Dim>::Constant(region.circle->radius);
      if (!s.domain.contains(region.circle->center - r) || !s.domain.contains(region.circle->center + r))
        throw InputError(s.file, o.path_of("circle"), "fluid region lies (partly) outside the domain");
    } else if (o.has("box")) {
      region.box = read_box(o, "box");
      if (!s.domain.contains(region.box->min) || !s.domain.contains(region.box->max))
        throw InputError(s.file, o.path_of("box"), "fluid region lies (partly) outside the domain");
    } else {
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
    if (o.has("pressure")) region.pressure_formula = read_formula(o, "pressure", constants);
    o.finish();
    s.fluid.push_back(std::move(region));
  }
}

void read_walls(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("walls")) return;
  const json& list = root.at("walls");
  const std::string path = root.path_of("walls");
  if (!list.is_array()) throw InputError(s.file, path, "expected an array of walls, found " + describe(list));
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonObject o(list[k], path + "/" + std::to_string(k), s.file);
    WallSpec<Dim> wall;
    wall.json_path = o.path();
    if (o.has("tank") == o.has("polyline"))
      throw InputError(s.file, o.path(), "expected exactly one of \"tank\" or \"polyline\", found " + describe(list[k]));
    if (o.has("tank")) {
      wall.tank = read_box(o, "tank");
      if (s.periodic[0] || s.periodic[1])
        throw InputError(s.file, o.path_of("tank"), "a tank has side walls, which a periodic domain cannot have; "
                                                    "use polylines for the walls");
    } else {
      wall.polyline = scene::as_points<Dim>(o.at("polyline"), o.path_of("polyline"), s.file, 2);
      wall.solid_on_right = o.choice("solid_side", {"right", "left"}, "right") == "right";
    }
    wall.layers = o.integer("layers", 3, 1, 10);
    o.finish();
    s.walls.push_back(std::move(wall));
  }
}

void read_output(JsonObject& root, Settings<Dim>& s) {
  JsonObject o = root.object("output");
  s.output.directory = o.string("directory");
  if (s.output.directory.empty()) o.fail("directory", "expected a directory name, found an empty string");
  s.output.interval = o.positive("interval");
  const std::string compression = o.choice("compression", {"lz4", "zlib", "none"}, "lz4");
  s.output.compression = compression == "zlib" ? Compression::zlib
                         : compression == "none" ? Compression::none
                                                 : Compression::lz4;
  if (o.has("fields")) {
    const json& fields = o.at("fields");
    if (!fields.is_array()) o.fail("fields", "expected an array of field names, found " + describe(fields));
    s.output.velocity = s.output.pressure = s.output.density = s.output.id = false;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string name = fields[k].is_string() ? fields[k].get<std::string>() : "";
      bool* flag = name == "velocity"    ? &s.output.velocity
                   : name == "pressure"  ? &s.output.pressure
                   : name == "density"   ? &s.output.density
                   : name == "id"        ? &s.output.id
                   : name == "vorticity" ? &s.output.vorticity
                                         : nullptr;
      if (!flag)
        throw InputError(s.file, o.path_of("fields") + "/" + std::to_string(k),
                         "expected one of \"velocity\", \"pressure\", \"density\", \"id\", \"vorticity\", found " +
                             describe(fields[k]));
      *flag = true;
    }
  }
  if (o.has("boundaries")) {
    const json& b = o.at("boundaries");
    if (!b.is_boolean()) o.fail("boundaries", "expected true or false, found " + describe(b));
    s.output.write_boundaries = b.get<bool>();
  }
  if (o.has("free_surface")) {
    JsonObject f = o.object("free_surface");
    FreeSurfaceOutput surface;
    if (f.has("profile_times")) surface.profile_times = scene::read_ascending_times(f, "profile_times");
    surface.profile_from = f.number("profile_from", s.domain.min.x());
    surface.profile_to = f.number("profile_to", s.domain.max.x());
    if (!(surface.profile_to > surface.profile_from))
      f.fail("profile_to", "expected profile_to > profile_from (" + std::to_string(surface.profile_from) + " m), found " +
                               std::to_string(surface.profile_to) + " m");
    surface.profile_spacing = f.positive("profile_spacing", 0.5 * s.particle_spacing);
    if (f.has("gauges")) surface.gauges = scene::read_numbers(f.at("gauges"), f.path_of("gauges"), s.file);
    surface.gauge_interval = f.positive("gauge_interval", s.output.interval);
    if (surface.profile_times.empty() && surface.gauges.empty())
      throw InputError(s.file, f.path(), "expected \"profile_times\" or \"gauges\" (or both), found neither");
    f.finish();
    s.output.free_surface = surface;
  }
  if (o.has("vorticity_grid")) {
    JsonObject g = o.object("vorticity_grid");
    VorticityGridOutput grid;
    grid.times = scene::read_ascending_times(g, "times");
    const Box<2> box = g.has("box") ? read_box(g, "box") : s.domain;
    grid.min = box.min;
    grid.max = box.max;
    grid.spacing = g.positive("spacing", s.particle_spacing);
    if ((grid.max - grid.min).maxCoeff() / grid.spacing > 20000.0)
      g.fail("spacing", "expected at most 20000 grid nodes along an axis, found spacing " + describe(g.raw().value("spacing", json(grid.spacing))));
    g.finish();
    s.output.vorticity_grid = grid;
  }
  if (o.has("pressure_probes")) {
    JsonObject p = o.object("pressure_probes");
    PressureProbesOutput probes;
    probes.points = scene::as_points<2>(p.at("points"), p.path_of("points"), s.file, 1);
    probes.interval = p.positive("interval", s.output.interval);
    p.finish();
    s.output.pressure_probes = probes;
  }
  if (o.has("still_water_level")) s.output.still_water_level = o.number("still_water_level");
  o.finish();
}

void read_limits(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("limits")) return;
  JsonObject l = root.object("limits");
  s.density_band = l.positive("density_band", 0.1);
  if (s.density_band >= 1.0) l.fail("density_band", "expected a fraction of rho0 in (0, 1), found " + describe(l.at("density_band")));
  s.neighbour_skin = l.positive("neighbour_skin", 0.25);
  l.finish();
}

}  // namespace

Settings<2> parse_scene(const json& scene, const std::string& file) {
  Settings<Dim> s;
  s.file = file;
  JsonObject root(scene, "", file);
  s.name = root.string("name", "scene");
  s.description = root.string("description", "");
  const int dimension = root.integer("dimension", 2, 2, 3);
  if (dimension != 2) root.fail("dimension", "only 2D scenes are supported so far, found 3");
  s.domain = read_box(root, "domain");
  read_kernel(root, s);
  read_periodic(root, s);
  read_fluid_properties(root, s);
  read_viscosity(root, s);
  read_density_filter(root, s);
  read_time(root, s);
  read_fluid(root, s);
  read_walls(root, s);
  s.boundary_pressure = root.choice("boundary_pressure", {"dynamic", "extrapolated"}, "dynamic") == "extrapolated"
                            ? boundaries::BoundaryPressure::extrapolated
                            : boundaries::BoundaryPressure::dynamic;
  scene::read_bodies(root, s);
  read_output(root, s);
  read_limits(root, s);
  if (root.has("particle_shifting")) {
    JsonObject shifting = root.object("particle_shifting");
    s.particle_shifting = shifting.positive("coefficient", 2.0);
    shifting.finish();
  }
  root.finish();

  // Whole-scene checks. First a bound on how many particles the lattice could make, before
  // making them: a typo in dp must be an error, not an exhausted machine.
  constexpr double particle_limit = 2e8;
  const Vec<Dim> extent = s.domain.max - s.domain.min;
  if (extent.prod() / (s.particle_spacing * s.particle_spacing) > particle_limit)
    throw InputError(file, "/particle_spacing",
                     "the domain would hold more than 2e8 fluid particles at particle_spacing = " +
                         scene.at("particle_spacing").dump() + " m");
  double wall_length = 0.0;
  for (const auto& w : s.walls) {
    if (w.tank) wall_length += w.layers * (2.0 * (w.tank->max - w.tank->min).sum() + 2.0 * w.layers * s.particle_spacing);
    for (std::size_t k = 0; k + 1 < w.polyline.size(); ++k)
      wall_length += w.layers * (w.polyline[k + 1] - w.polyline[k]).norm();
  }
  if (wall_length / s.particle_spacing > particle_limit)
    throw InputError(file, "/walls", "the walls would hold more than 2e8 particles at this particle_spacing");
  const auto walls = scene::wall_points(s);
  const auto fluid = scene::fluid_points(s, walls);
  if (fluid.position.empty())
    throw InputError(file, "/fluid", "no fluid particle fits on the lattice at particle_spacing = " + scene.at("particle_spacing").dump() + " m");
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

Settings<2> load_scene(const std::string& path, const std::vector<std::string>& overrides) {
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
  return parse_scene(scene, path);
}

}  // namespace impulse
