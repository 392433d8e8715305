#include "impulse/scene/scene_readers.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "impulse/geometry/prism.hpp"
#include "impulse/scene/geometry.hpp"

namespace impulse::scene {

std::string names_of(const std::vector<std::string>& variables) {
  std::string names;
  for (std::size_t k = 0; k < variables.size(); ++k)
    names += (k == 0 ? "" : k + 1 == variables.size() ? " and " : ", ") + variables[k];
  return names;
}

template <int Dim>
Box<Dim> read_box(JsonObject& parent, const std::string& key) {
  JsonObject o = parent.object(key);
  Box<Dim> box{as_vector<Dim>(o.at("min"), o.path_of("min"), o.file()),
               as_vector<Dim>(o.at("max"), o.path_of("max"), o.file())};
  o.finish();
  for (int d = 0; d < Dim; ++d)
    if (!(box.max[d] > box.min[d]))
      throw InputError(o.file(), o.path(),
                       "expected max > min in every coordinate, found min " + describe(o.at("min")) + " and max " +
                           describe(o.at("max")));
  return box;
}

template Box<2> read_box<2>(JsonObject&, const std::string&);
template Box<3> read_box<3>(JsonObject&, const std::string&);

geometry::SharedSurface read_stl_surface(JsonObject& parent, const std::string& key) {
  const json& value = parent.at(key);
  std::string name;
  double scale = 1.0;
  Vec<3> translate = Vec<3>::Zero();
  if (value.is_string()) {
    name = value.get<std::string>();
  } else {
    if (!value.is_object())
      throw InputError(parent.file(), parent.path_of(key),
                       "expected the path of an STL file or {\"file\": path, \"scale\": s, \"translate\": [x, y, z]}, "
                       "found " +
                           describe(value));
    JsonObject o = parent.object(key);
    name = o.string("file");
    scale = o.positive("scale", 1.0);
    if (o.has("translate")) translate = as_vector<3>(o.at("translate"), o.path_of("translate"), o.file());
    o.finish();
  }
  std::filesystem::path file = name;
  if (file.is_relative()) file = std::filesystem::path(parent.file()).parent_path() / file;
  try {
    return geometry::read_stl(file.string(), scale, translate);
  } catch (const std::runtime_error& e) {
    throw InputError(parent.file(), parent.path_of(key), e.what());
  }
}

geometry::SharedSurface read_prism_surface(JsonObject& parent, const std::string& key) {
  JsonObject o = parent.object(key);
  const auto polygon = as_points<2>(o.at("polygon"), o.path_of("polygon"), o.file(), 3);
  if (polygon_self_intersects(polygon)) o.fail("polygon", "the polygon intersects itself");
  const auto z = read_numbers(o.at("z"), o.path_of("z"), o.file());
  if (z.size() != 2 || !(z[1] > z[0])) o.fail("z", "expected [z0, z1] with z1 > z0, found " + describe(o.at("z")));
  o.finish();
  try {
    return std::make_shared<const geometry::ClosedSurface>(geometry::prism_mesh(polygon, z[0], z[1]));
  } catch (const std::invalid_argument& e) {
    throw InputError(o.file(), o.path(), e.what());
  }
}

std::string surface_key(JsonObject& o) { return o.has("stl") ? "stl" : "prism"; }

geometry::SharedSurface read_closed_surface(JsonObject& o) {
  const std::string key = surface_key(o);
  return key == "stl" ? read_stl_surface(o, key) : read_prism_surface(o, key);
}

std::map<std::string, double> read_constants(JsonObject c) {
  std::map<std::string, double> constants;
  // Every key of the object is a constant's name: mark them all as known by reading them.
  for (const auto& [name, value] : c.raw().items()) constants[name] = c.number(name);
  c.finish();
  return constants;
}

std::vector<double> read_numbers(const json& value, const std::string& path, const std::string& file) {
  if (!value.is_array()) throw InputError(file, path, "expected an array of numbers, found " + describe(value));
  std::vector<double> numbers;
  for (std::size_t k = 0; k < value.size(); ++k)
    numbers.push_back(as_number(value[k], path + "/" + std::to_string(k), file));
  return numbers;
}

std::vector<double> read_ascending_times(JsonObject& o, const std::string& key) {
  std::vector<double> times = read_numbers(o.at(key), o.path_of(key), o.file());
  for (std::size_t k = 0; k < times.size(); ++k)
    if (!(times[k] >= 0.0) || (k > 0 && !(times[k] > times[k - 1])))
      throw InputError(o.file(), o.path_of(key) + "/" + std::to_string(k),
                       "expected times >= 0 s in ascending order, found " + describe(o.at(key)[k]));
  return times;
}

SharedExpression read_formula(const json& value, const std::string& path, const std::string& file,
                              const std::map<std::string, double>& constants,
                              const std::vector<std::string>& variables) {
  if (!value.is_number() && !value.is_string())
    throw InputError(file, path,
                     "expected a number or a formula of " + names_of(variables) + ", found " + describe(value));
  const std::string text = value.is_number() ? value.dump() : value.get<std::string>();
  return std::make_shared<Expression>(text, variables, constants, file, path);
}

SharedExpression read_formula(JsonObject& o, const std::string& key, const std::map<std::string, double>& constants,
                              const std::vector<std::string>& variables) {
  return read_formula(o.at(key), o.path_of(key), o.file(), constants, variables);
}

}  // namespace impulse::scene
