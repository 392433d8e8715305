// "bodies": rigid bodies, their shapes and motion laws (docs/scene-format.md, "bodies").
#include "impulse/scene/load_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "impulse/scene/geometry.hpp"
#include "impulse/scene/options.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse::scene {

namespace {

using bodies::Shape;

// The variables a velocity law's formulas may use, in the order the body binds them
// (bodies/body.cpp, law_arguments).
template <int Dim>
std::vector<std::string> law_variables() {
  if constexpr (Dim == 2)
    return {"t", "x", "y", "angle", "bottom", "top"};
  else
    return {"t", "x", "y", "z", "bottom", "top"};
}

// Every shape's corners (or bounding box) inside the domain, and the shape not smaller than two
// particle spacings across.
template <int Dim>
void check_extent(JsonObject& o, const Settings<Dim>& s, const Shape<Dim>& shape,
                  const std::vector<Vec<Dim>>& corners) {
  for (const auto& x : corners)
    if (!s.domain.contains(x)) throw InputError(s.file, o.path(), "the body lies (partly) outside the domain");
  const double size = std::pow(std::abs(bodies::volume(shape)), 1.0 / Dim);
  if (size < 2.0 * s.particle_spacing)
    throw InputError(s.file, o.path(),
                     "the body is smaller than two particle spacings (" + std::to_string(size) + " m across)");
}

Shape<3> read_shape(JsonObject& o, const Settings<3>& s) {
  const int surfaces = int(o.has("stl")) + int(o.has("prism"));
  if (int(o.has("box")) + int(o.has("sphere")) + int(o.has("cylinder")) + surfaces != 1)
    throw InputError(s.file, o.path(),
                     "expected exactly one of \"box\", \"sphere\", \"cylinder\" (its axis along z), \"stl\" or "
                     "\"prism\", found " +
                         describe(o.raw()));
  Shape<3> shape;
  if (surfaces) {
    shape.type = Shape<3>::Type::mesh;
    shape.surface = read_closed_surface(o);
    shape.lattice_origin = s.domain.min;  // the fluid's lattice (scene/lattice.hpp)
    check_extent<3>(o, s, shape, {shape.surface->lower(), shape.surface->upper()});
    return shape;
  }
  if (o.has("box")) {
    const Box<3> box = read_box<3>(o, "box");
    shape.type = Shape<3>::Type::box;
    shape.min = box.min;
    shape.max = box.max;
  } else {
    const bool sphere = o.has("sphere");
    JsonObject c = o.object(sphere ? "sphere" : "cylinder");
    shape.type = sphere ? Shape<3>::Type::sphere : Shape<3>::Type::cylinder;
    shape.center = as_vector<3>(c.at("center"), c.path_of("center"), s.file);
    shape.radius = c.positive("radius");
    if (!sphere) shape.length = c.positive("length");
    c.finish();
  }
  const Vec<3> half = shape.type == Shape<3>::Type::box      ? Vec<3>(0.5 * (shape.max - shape.min))
                      : shape.type == Shape<3>::Type::sphere ? Vec<3>::Constant(shape.radius)
                                                             : Vec<3>(shape.radius, shape.radius, 0.5 * shape.length);
  const Vec<3> c = bodies::centroid(shape);
  check_extent<3>(o, s, shape, {c - half, c + half});
  return shape;
}

Shape<2> read_shape(JsonObject& o, const Settings<2>& s) {
  if (int(o.has("box")) + int(o.has("circle")) + int(o.has("polygon")) != 1)
    throw InputError(s.file, o.path(),
                     "expected exactly one of \"box\", \"circle\" or \"polygon\", found " + describe(o.raw()));
  Shape<2> shape;
  std::vector<Vec<2>> corners;
  if (o.has("box")) {
    const Box<2> box = read_box<2>(o, "box");
    shape.type = Shape<2>::Type::box;
    shape.min = box.min;
    shape.max = box.max;
    corners = {box.min, box.max};
  } else if (o.has("circle")) {
    JsonObject c = o.object("circle");
    shape.type = Shape<2>::Type::circle;
    shape.center = as_vector<2>(c.at("center"), c.path_of("center"), s.file);
    shape.radius = c.positive("radius");
    c.finish();
    corners = {shape.center.array() - shape.radius, shape.center.array() + shape.radius};
  } else {
    shape.type = Shape<2>::Type::polygon;
    shape.vertices = as_points<2>(o.at("polygon"), o.path_of("polygon"), s.file, 3);
    if (polygon_self_intersects(shape.vertices)) o.fail("polygon", "the polygon intersects itself");
    if (bodies::volume(shape) < 0.0) std::reverse(shape.vertices.begin(), shape.vertices.end());  // counter-clockwise
    corners = shape.vertices;
  }
  check_extent<2>(o, s, shape, corners);
  return shape;
}

// A CSV file with a header naming its columns (t and any of dx, dy, angle; 3D: dx, dy, dz, rx, ry,
// rz), relative to the scene file.
std::map<std::string, std::vector<double>> read_table_file(const std::string& name, const std::string& path,
                                                           const std::string& scene_file) {
  std::filesystem::path file = name;
  if (file.is_relative()) file = std::filesystem::path(scene_file).parent_path() / file;
  std::ifstream in(file);
  if (!in) throw InputError(scene_file, path, "cannot open the motion table \"" + file.string() + "\"");
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string field;
    std::vector<std::string> values;
    while (std::getline(fields, field, ',')) values.push_back(field);
    if (header.empty()) {
      header = values;
      continue;
    }
    if (values.size() != header.size())
      throw InputError(scene_file, path,
                       file.string() + " line " + std::to_string(line_number) + ": expected " +
                           std::to_string(header.size()) + " values, found " + std::to_string(values.size()));
    for (std::size_t k = 0; k < values.size(); ++k) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(values[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || !std::isfinite(v))
        throw InputError(scene_file, path,
                         file.string() + " line " + std::to_string(line_number) + ": expected a number, found \"" +
                             values[k] + "\"");
      columns[header[k]].push_back(v);
    }
  }
  return columns;
}

// The columns of a motion table besides t: the displacement's, then the rotation's.
template <int Dim>
std::vector<std::string> table_columns() {
  if constexpr (Dim == 2)
    return {"dx", "dy", "angle"};
  else
    return {"dx", "dy", "dz", "rx", "ry", "rz"};
}

template <int Dim>
bodies::TableMotion<Dim> read_table(JsonObject& m, const std::string& scene_file) {
  const auto names = table_columns<Dim>();
  std::map<std::string, std::vector<double>> columns;
  if (m.has("file")) {
    columns = read_table_file(m.string("file"), m.path_of("file"), scene_file);
    for (const auto& [name, values] : columns)
      if (name != "t" && std::find(names.begin(), names.end(), name) == names.end())
        m.fail("file", "unknown column \"" + name + "\" (expected t and any of " + names_of(names) + ")");
  } else {
    for (const std::string& name : names)
      if (m.has(name)) columns[name] = scene::read_numbers(m.at(name), m.path_of(name), scene_file);
    if (m.has("t")) columns["t"] = scene::read_numbers(m.at("t"), m.path_of("t"), scene_file);
  }
  const std::string where = m.has("file") ? m.path_of("file") : m.path();
  if (!columns.count("t") || columns["t"].size() < 2)
    throw InputError(scene_file, where, "a motion table needs a time column \"t\" with at least 2 entries");
  bodies::TableMotion<Dim> table;
  table.time = columns["t"];
  const std::size_t n = table.time.size();
  for (std::size_t k = 1; k < n; ++k)
    if (!(table.time[k] > table.time[k - 1]))
      throw InputError(scene_file, where,
                       "the times of a motion table must increase; entry " + std::to_string(k) +
                           " (t = " + std::to_string(table.time[k]) + " s) does not");
  for (const std::string& name : names)
    if (columns.count(name) && columns[name].size() != n)
      throw InputError(scene_file, where,
                       "column \"" + name + "\" has " + std::to_string(columns[name].size()) + " entries, \"t\" has " +
                           std::to_string(n));
  auto column = [&](const std::string& name) {
    return columns.count(name) ? columns[name] : std::vector<double>(n, 0.0);
  };
  const auto dx = column("dx"), dy = column("dy");
  if constexpr (Dim == 2) {
    for (std::size_t k = 0; k < n; ++k) table.displacement.emplace_back(dx[k], dy[k]);
    table.rotation = column("angle");
  } else {
    const auto dz = column("dz"), rx = column("rx"), ry = column("ry"), rz = column("rz");
    for (std::size_t k = 0; k < n; ++k) {
      table.displacement.emplace_back(dx[k], dy[k], dz[k]);
      const Vec<3> r(rx[k], ry[k], rz[k]);
      table.rotation.push_back(bodies::turned(bodies::unrotated<3>(), r, 1.0));
    }
  }
  return table;
}

// "coupled": mass or density, inertia, constraint and start velocities.
template <int Dim>
bodies::Coupled<Dim> read_coupled(JsonObject& o, JsonObject& m, const Shape<Dim>& shape, const Settings<Dim>& s) {
  bodies::Coupled<Dim> c;
  if (m.has("density") == m.has("mass"))
    throw InputError(s.file, m.path(),
                     Dim == 2 ? "a coupled body needs exactly one of \"density\" (kg/m^3) or \"mass\" (kg per metre "
                                "of depth)"
                              : "a coupled body needs exactly one of \"density\" (kg/m^3) or \"mass\" (kg)");
  c.mass = m.has("density") ? m.positive("density") * bodies::volume(shape) : m.positive("mass");
  c.inertia = c.mass * bodies::inertia_per_mass(shape);
  if constexpr (Dim == 2) {
    if (m.has("inertia")) c.inertia = m.positive("inertia");
    c.angular_velocity = m.number("angular_velocity", 0.0);
  } else {
    if (m.has("inertia")) {
      c.inertia = as_vector<3>(m.at("inertia"), m.path_of("inertia"), s.file);
      if (!(c.inertia.minCoeff() > 0.0))
        m.fail("inertia",
               "expected the three principal moments (kg m^2, about x, y, z through the centroid), each > 0");
    }
    if (m.has("angular_velocity"))
      c.angular_velocity = as_vector<3>(m.at("angular_velocity"), m.path_of("angular_velocity"), s.file);
  }
  c.constraint = read_option(m, options::constraint);
  if (m.has("rotation")) {
    if (!m.at("rotation").is_boolean())
      m.fail("rotation", "expected true or false, found " + describe(m.at("rotation")));
    c.rotation = m.at("rotation").get<bool>();
  }
  c.friction = m.number("friction", 0.5);
  if (c.friction < 0.0) m.fail("friction", "expected a coefficient >= 0, found " + describe(m.at("friction")));
  if (m.has("velocity")) c.velocity = as_vector<Dim>(m.at("velocity"), m.path_of("velocity"), s.file);
  if (m.has("slide_along")) {
    const Vec<Dim> d = as_vector<Dim>(m.at("slide_along"), m.path_of("slide_along"), s.file);
    if (!(d.norm() > 0.0)) m.fail("slide_along", "expected a direction, found the zero vector");
    if (c.constraint != bodies::Constraint::none)
      m.fail("slide_along", "a body on a slider takes no \"constraint\" (the slider is its constraint)");
    if (m.has("rotation") && c.rotation)
      m.fail("rotation", "a body on a slider does not turn; leave \"rotation\" out or set it false");
    c.slide_direction = d.normalized();
  }
  if (m.has("hinge")) {
    JsonObject h = m.object("hinge");
    typename bodies::Coupled<Dim>::Hinge hinge;
    hinge.pivot = as_vector<Dim>(h.at("pivot"), h.path_of("pivot"), s.file);
    if constexpr (Dim == 2) {
      hinge.axis = 1.0;
    } else {
      const Vec<3> a = as_vector<3>(h.at("axis"), h.path_of("axis"), s.file);
      if (!(a.norm() > 0.0)) h.fail("axis", "expected a direction, found the zero vector");
      hinge.axis = a.normalized();
    }
    h.finish();
    if (c.constraint != bodies::Constraint::none)
      m.fail("hinge", "a hinged body takes no \"constraint\" (the hinge is its constraint)");
    if (c.slide_direction) m.fail("hinge", "a body is either on a slider or hinged, not both");
    if (!c.rotation) m.fail("rotation", "a hinged body turns about its hinge; leave \"rotation\" out or set it true");
    c.hinge = hinge;
  }
  if (!bodies::is_convex(shape))
    throw InputError(s.file, o.path_of(Dim == 2 ? "polygon" : surface_key(o)),
                     "a coupled body must be convex (Bullet collides convex shapes)");
  if constexpr (Dim == 3)
    if (shape.type == Shape<3>::Type::mesh && c.rotation && !c.slide_direction) {
      // The bodies turn about principal axes that are the scene's at t = 0.
      const Mat<3> inertia = geometry::enclosed_inertia_per_mass(shape.surface->mesh());
      const Mat<3> products = inertia - Mat<3>(inertia.diagonal().asDiagonal());
      if (products.cwiseAbs().maxCoeff() > 1e-6 * inertia.trace())
        throw InputError(s.file, o.path_of(surface_key(o)),
                         "a coupled body that turns needs the scene's axes as its principal axes of inertia, and this "
                         "mesh's products of inertia are not zero (largest " +
                             std::to_string(products.cwiseAbs().maxCoeff()) + " m^2 per kg against moments of " +
                             std::to_string(inertia.diagonal().minCoeff()) + " to " +
                             std::to_string(inertia.diagonal().maxCoeff()) +
                             "): turn the mesh to its principal axes, or set \"rotation\" false");
    }
  return c;
}

template <int Dim>
bodies::Motion<Dim> read_motion(JsonObject& o, const Shape<Dim>& shape, const Settings<Dim>& s) {
  JsonObject m = o.object("motion");
  const std::vector<std::string> types{"fixed", "velocity", "sinusoidal", "rotation", "table", "coupled"};
  const std::string type = m.choice("type", types, "fixed");
  bodies::Motion<Dim> motion = bodies::Fixed{};
  if (type == "velocity") {
    std::map<std::string, double> constants;
    if (m.has("constants")) constants = read_constants(m.object("constants"));
    bodies::VelocityLaw<Dim> law;
    const auto variables = law_variables<Dim>();
    const json& v = m.at("velocity");
    if (!v.is_array() || v.size() != Dim)
      m.fail("velocity", std::string(Dim == 2 ? "expected [u, v]" : "expected [u, v, w]") +
                             ", each a number or a formula of " + names_of(variables) + ", found " + describe(v));
    for (std::size_t d = 0; d < Dim; ++d)
      law.velocity[d] =
          read_formula(v[d], m.path_of("velocity") + "/" + std::to_string(d), s.file, constants, variables);
    if constexpr (Dim == 2) {
      if (m.has("angular_velocity")) law.angular_velocity = read_formula(m, "angular_velocity", constants, variables);
    }
    if (m.has("stop_when")) law.stop_when = read_formula(m, "stop_when", constants, variables);
    motion = law;
  } else if (type == "sinusoidal") {
    bodies::SinusoidalTranslation<Dim> law;
    law.amplitude = as_vector<Dim>(m.at("amplitude"), m.path_of("amplitude"), s.file);
    law.period = m.positive("period");
    law.phase = m.number("phase", 0.0);
    motion = law;
  } else if (type == "coupled") {
    motion = read_coupled(o, m, shape, s);
  } else if (type == "rotation") {
    bodies::RotationAbout<Dim> law;
    law.pivot = as_vector<Dim>(m.at("pivot"), m.path_of("pivot"), s.file);
    if constexpr (Dim == 2)
      law.angular_velocity = m.number("angular_velocity");
    else
      law.angular_velocity = as_vector<3>(m.at("angular_velocity"), m.path_of("angular_velocity"), s.file);
    motion = law;
  } else if (type == "table") {
    motion = read_table<Dim>(m, s.file);
  }
  m.finish();
  return motion;
}

// "pressure_sensors" and "load_reference": what bodies/<name>.csv and <name>_pressure.csv add.
// A sensor must lie on the body's surface (within one particle spacing of it, as the body's
// boundary particles do); its interval defaults to the frames' (read_output fills it in).
BodyLoadsOutput read_loads(JsonObject& o, const Shape<2>& shape, const Settings<2>& s) {
  BodyLoadsOutput loads;
  if (o.has("pressure_sensors")) {
    JsonObject p = o.object("pressure_sensors");
    loads.sensors = as_points<2>(p.at("points"), p.path_of("points"), s.file, 1);
    const Vec<2> centre = bodies::centroid(shape);
    for (std::size_t k = 0; k < loads.sensors.size(); ++k) {
      const double distance = bodies::distance_to_surface(shape, centre + loads.sensors[k]);
      if (distance > s.particle_spacing)
        throw InputError(s.file, p.path_of("points") + "/" + std::to_string(k),
                         "expected a point on the body's surface, in the body frame (m from its centroid, which is "
                         "at (" +
                             std::to_string(centre.x()) + ", " + std::to_string(centre.y()) + ")), found one " +
                             std::to_string(distance) + " m from the surface");
    }
    if (p.has("interval")) loads.sensor_interval = p.positive("interval");
    p.finish();
  }
  if (o.has("load_reference")) {
    JsonObject r = o.object("load_reference");
    loads.reference_speed = r.positive("speed");
    loads.reference_length = r.positive("length");
    r.finish();
  }
  return loads;
}

// A body in a periodic domain: its particles are wrapped into the period, so along a periodic
// axis it may be at most one period long (check_extent keeps it inside the domain), and one
// that spans the period (an infinite prism, as in a slab) may only turn about that axis: turned
// about another, its ends would cross its own images.
template <int Dim>
void check_periodic_extent(JsonObject& o, const Settings<Dim>& s, const bodies::BodySpec<Dim>& body) {
  if (std::find(s.periodic.begin(), s.periodic.end(), true) == s.periodic.end()) return;
  std::vector<Vec<Dim>> points;
  if constexpr (Dim == 2)
    points = bodies::outline(body.shape, s.particle_spacing);
  else
    points = bodies::surface(body.shape, s.particle_spacing).vertices;
  for (int d = 0; d < Dim; ++d) {
    if (!s.periodic[d] || points.empty()) continue;
    double low = points.front()[d], high = low;
    for (const auto& x : points) low = std::min(low, x[d]), high = std::max(high, x[d]);
    const double period = s.domain.max[d] - s.domain.min[d];
    if (high - low > period - s.particle_spacing && bodies::turns_off_axis<Dim>(body.motion, d))
      throw InputError(s.file, o.path(),
                       std::string("the body spans the period along the periodic axis ") + "xyz"[d] + " (" +
                           std::to_string(high - low) + " m of " + std::to_string(period) +
                           " m), so it may only turn about that axis, and its motion turns it about another: " +
                           (Dim == 3 && d == 2 ? "give it \"constraint\": \"xy_plane\" or \"rotation\": false"
                                               : "give it no rotation"));
  }
}

}  // namespace

template <int Dim>
void read_bodies(JsonObject& root, Settings<Dim>& s) {
  if (!root.has("bodies")) return;
  const json& list = root.at("bodies");
  const std::string path = root.path_of("bodies");
  if (!list.is_array()) throw InputError(s.file, path, "expected an array of bodies, found " + describe(list));
  std::set<std::string> names;
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonObject o(list[k], path + "/" + std::to_string(k), s.file);
    bodies::BodySpec<Dim> body;
    body.json_path = o.path();
    body.name = o.string("name");
    const bool usable = !body.name.empty() &&
                        body.name.find_first_not_of(
                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == std::string::npos;
    if (!usable)
      o.fail("name",
             "expected a name of letters, digits, _ and - (it names output files), found " + describe(o.at("name")));
    if (!names.insert(body.name).second) o.fail("name", "another body already has the name \"" + body.name + "\"");
    body.shape = read_shape(o, s);
    body.layers = o.integer("layers", 3, 1, 10);
    body.motion = o.has("motion") ? read_motion(o, body.shape, s) : bodies::Motion<Dim>{bodies::Fixed{}};
    check_periodic_extent(o, s, body);
    if constexpr (Dim == 2) {
      if (o.has("pressure_sensors") || o.has("load_reference"))
        s.output.body_loads[body.name] = read_loads(o, body.shape, s);
    } else {
      for (const char* key : {"pressure_sensors", "load_reference"})
        if (o.has(key)) o.fail(key, "pressure sensors and force coefficients are 2D so far");
    }
    o.finish();
    s.bodies.push_back(std::move(body));
  }
}

template void read_bodies(JsonObject&, Settings<2>&);
template void read_bodies(JsonObject&, Settings<3>&);

}  // namespace impulse::scene
