#include "impulse/scene/load_output.hpp"

#include "impulse/scene/options.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse::scene {

template <int Dim>
void read_output(JsonObject& root, Settings<Dim>& s) {
  JsonObject o = root.object("output");
  s.output.directory = o.string("directory");
  if (s.output.directory.empty()) o.fail("directory", "expected a directory name, found an empty string");
  s.output.interval = o.positive("interval");
  s.output.compression = read_option(o, options::compression);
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
  s.output.write_boundaries = o.boolean("boundaries", s.output.write_boundaries);
  if (o.has("free_surface")) {
    JsonObject f = o.object("free_surface");
    FreeSurfaceOutput<Dim> surface;
    if (f.has("profile_times")) {
      if constexpr (Dim == 3) f.fail("profile_times", "profiles are 2D only so far; a 3D scene can have gauges");
      surface.profile_times = read_ascending_times(f, "profile_times");
    }
    surface.profile_from = f.number("profile_from", s.domain.min.x());
    surface.profile_to = f.number("profile_to", s.domain.max.x());
    if (!(surface.profile_to > surface.profile_from))
      f.fail("profile_to", "expected profile_to > profile_from (" + std::to_string(surface.profile_from) +
                               " m), found " + std::to_string(surface.profile_to) + " m");
    surface.profile_spacing = f.positive("profile_spacing", 0.5 * s.particle_spacing);
    if (f.has("gauges")) {
      if constexpr (Dim == 2)
        surface.gauges = read_numbers(f.at("gauges"), f.path_of("gauges"), s.file);
      else  // (x, z) of each vertical line
        surface.gauges = as_points<2>(f.at("gauges"), f.path_of("gauges"), s.file, 1);
    }
    surface.gauge_interval = f.positive("gauge_interval", s.output.interval);
    if (surface.profile_times.empty() && surface.gauges.empty())
      throw InputError(s.file, f.path(), "expected \"profile_times\" or \"gauges\" (or both), found neither");
    f.finish();
    s.output.free_surface = surface;
  }
  if (o.has("pressure_probes")) {
    JsonObject p = o.object("pressure_probes");
    PressureProbesOutput<Dim> probes;
    probes.points = as_points<Dim>(p.at("points"), p.path_of("points"), s.file, 1);
    probes.interval = p.positive("interval", s.output.interval);
    p.finish();
    s.output.pressure_probes = probes;
  }
  if (o.has("vorticity_grid")) {
    JsonObject g = o.object("vorticity_grid");
    VorticityGridOutput<Dim> grid;
    grid.times = read_ascending_times(g, "times");
    const Box<Dim> box = g.has("box") ? read_box<Dim>(g, "box") : s.domain;
    grid.min = box.min;
    grid.max = box.max;
    grid.spacing = g.positive("spacing", s.particle_spacing);
    const double nodes = ((grid.max - grid.min) / grid.spacing).array().floor().matrix().prod();
    if ((grid.max - grid.min).maxCoeff() / grid.spacing > 20000.0 || (Dim == 3 && nodes > 1e8))
      g.fail("spacing", std::string(Dim == 2 ? "expected at most 20000 grid nodes along an axis"
                                             : "expected at most 20000 grid nodes along an axis and 1e8 in all") +
                            ", found spacing " + describe(g.raw().value("spacing", json(grid.spacing))));
    g.finish();
    s.output.vorticity_grid = grid;
  }
  if constexpr (Dim == 3) {
    if (o.has("still_water_level"))
      o.fail("still_water_level", "this output is 2D only so far; a 3D scene cannot ask for it");
  } else {
    if (o.has("still_water_level")) s.output.still_water_level = o.number("still_water_level");
  }
  o.finish();
  for (auto& [name, loads] : s.output.body_loads)  // read with the bodies, before the frames' interval
    if (loads.sensor_interval == 0.0) loads.sensor_interval = s.output.interval;
}

template void read_output(JsonObject&, Settings<2>&);
template void read_output(JsonObject&, Settings<3>&);

}  // namespace impulse::scene
