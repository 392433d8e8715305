#include "impulse/scene/load_numerics.hpp"

#include <cmath>

#include "impulse/scene/options.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse::scene {

namespace {

template <int Dim>
std::string axis_names() {
  return Dim == 2 ? "\"x\", \"y\"" : "\"x\", \"y\", \"z\"";
}

}  // namespace

template <int Dim>
void read_kernel(JsonObject& root, Settings<Dim>& s) {
  s.kernel = read_option(root, options::kernel);
  s.particle_spacing = root.positive("particle_spacing");
  s.smoothing_length_ratio = root.positive("smoothing_length_ratio", 1.3);
  if (s.smoothing_length_ratio < 0.9 || s.smoothing_length_ratio > 3.0)
    root.fail("smoothing_length_ratio",
              "expected h/dp in [0.9, 3], found " + describe(root.at("smoothing_length_ratio")));
}

template <int Dim>
void read_limits(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("limits")) return;
  JsonObject l = root.object("limits");
  s.density_band = l.positive("density_band", 0.1);
  if (s.density_band >= 1.0)
    l.fail("density_band", "expected a fraction of rho0 in (0, 1), found " + describe(l.at("density_band")));
  s.neighbour_skin = l.positive("neighbour_skin", 0.25);
  s.vector_pair_passes = l.choice("pair_passes", {"vector", "scalar"}, "vector") == "vector";
  s.single_precision_pairs = l.choice("pair_precision", {"double", "single"}, "double") == "single";
  if (s.single_precision_pairs && !s.vector_pair_passes)
    l.fail("pair_precision", "\"single\" runs on the vector pair passes, found pair_passes = \"scalar\"");
  l.finish();
}

// "periodic": a list of axis names ("x", "y", and "z" in 3D): the period is the domain; it must hold a whole number of
// particle spacings and at least three neighbour reaches: the minimum image needs the reach
// below half the period, and the cell grid wraps an axis only with at least five cells of half a reach.
template <int Dim>
void read_periodic(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("periodic")) return;
  const json& axes = root.at("periodic");
  const std::string path = root.path_of("periodic");
  if (!axes.is_array())
    throw InputError(s.file, path,
                     "expected an array of axis names (" + axis_names<Dim>() + "), found " + describe(axes));
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string name = axes[k].is_string() ? axes[k].get<std::string>() : "";
    const int d = name == "x" ? 0 : name == "y" ? 1 : name == "z" && Dim == 3 ? 2 : -1;
    const std::string at = path + "/" + std::to_string(k);
    if (d < 0) throw InputError(s.file, at, "expected one of " + axis_names<Dim>() + ", found " + describe(axes[k]));
    const double length = s.domain.max[d] - s.domain.min[d];
    const double cells = length / s.particle_spacing;
    if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
      throw InputError(s.file, at,
                       "the domain length along a periodic axis (" + std::to_string(length) +
                           " m) must be a whole number of particle spacings");
    const double reach = s.neighbour_reach();
    if (length < 3.0 * reach)
      throw InputError(s.file, at,
                       "the domain is too short along a periodic axis: it must be at least 3 neighbour "
                       "reaches, kernel support + skin (" +
                           std::to_string(3.0 * reach) + " m)");
    s.periodic[d] = true;
  }
}

template <int Dim>
void read_density_filter(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("density_filter")) return;
  JsonObject f = root.object("density_filter");
  s.density_filter = read_option(f, options::density_filter);
  s.density_diffusion = f.number("delta_sph", 0.0);
  if (s.density_diffusion < 0.0 || s.density_diffusion > 1.0)
    f.fail("delta_sph", "expected a delta-SPH coefficient in [0, 1], found " + describe(f.at("delta_sph")));
  s.density_diffusion_form = read_option(f, options::density_diffusion_form);
  s.density_filter_every = f.integer("every", 30, 1, 1000000);  // kept when off, so --set can toggle
  f.finish();
}

template <int Dim>
void read_time(JsonObject& root, Settings<Dim>& s) {
  JsonObject t = root.object("time");
  s.integrator = read_option(t, options::integrator);
  s.cfl = t.positive("cfl", 0.2);
  if (s.cfl > 1.0) t.fail("cfl", "expected a CFL number in (0, 1], found " + describe(t.at("cfl")));
  if (t.has("fixed_dt")) s.fixed_time_step = t.positive("fixed_dt");
  if (s.integrator == IntegratorType::verlet) s.verlet_euler_every = t.integer("verlet_euler_every", 40, 1, 1000000);
  s.end_time = t.number("end");
  if (!(s.end_time > 0.0)) t.fail("end", "expected an end time > 0 s, found " + describe(t.at("end")));
  t.finish();
}

template <int Dim>
void read_boundary_pressure(JsonObject& root, Settings<Dim>& s) {
  s.boundary_pressure = read_option(root, options::boundary_pressure);
}

template <int Dim>
void read_particle_shifting(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("particle_shifting")) return;
  JsonObject shifting = root.object("particle_shifting");
  s.particle_shifting = shifting.positive("coefficient", 2.0);
  shifting.finish();
}

template void read_kernel(JsonObject&, Settings<2>&);
template void read_kernel(JsonObject&, Settings<3>&);
template void read_limits(JsonObject&, Settings<2>&);
template void read_limits(JsonObject&, Settings<3>&);
template void read_periodic(JsonObject&, Settings<2>&);
template void read_periodic(JsonObject&, Settings<3>&);
template void read_density_filter(JsonObject&, Settings<2>&);
template void read_density_filter(JsonObject&, Settings<3>&);
template void read_time(JsonObject&, Settings<2>&);
template void read_time(JsonObject&, Settings<3>&);
template void read_boundary_pressure(JsonObject&, Settings<2>&);
template void read_boundary_pressure(JsonObject&, Settings<3>&);
template void read_particle_shifting(JsonObject&, Settings<2>&);
template void read_particle_shifting(JsonObject&, Settings<3>&);

}  // namespace impulse::scene
