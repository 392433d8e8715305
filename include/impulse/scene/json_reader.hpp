#pragma once
// Reading JSON with messages a user can act on: every accessor knows the file and the JSON
// pointer of what it reads, and says what was expected and what was found.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "impulse/errors.hpp"
#include "impulse/vector.hpp"

namespace impulse::scene {

using nlohmann::json;

// A short, printable description of a JSON value ("the string \"abc\"", "the number -1").
std::string describe(const json& value);

// A JSON object whose keys must all be read: finish() rejects the ones nobody asked for.
class JsonObject {
 public:
  JsonObject(const json& value, std::string path, std::string file);

  bool has(const std::string& key);        // also marks the key as known
  const json& at(const std::string& key);  // required
  std::string path_of(const std::string& key) const { return path_ + "/" + key; }

  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key);
  double positive(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback, int lowest, int highest);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed, const std::string& fallback);
  JsonObject object(const std::string& key);

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  void finish() const;  // unknown keys are errors: a typo must not pass silently

  const std::string& path() const { return path_; }
  const json& raw() const { return value_; }
  const std::string& file() const { return file_; }

 private:
  const json& value_;
  std::string path_;
  std::string file_;
  std::set<std::string> known_;
};

double as_number(const json& value, const std::string& path, const std::string& file);

template <int Dim>
Vec<Dim> as_vector(const json& value, const std::string& path, const std::string& file) {
  if (!value.is_array() || value.size() != Dim)
    throw InputError(file, path, "expected an array of " + std::to_string(Dim) + " numbers, found " + describe(value));
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d)
    v[d] = as_number(value[static_cast<std::size_t>(d)], path + "/" + std::to_string(d), file);
  return v;
}

template <int Dim>
std::vector<Vec<Dim>> as_points(const json& value, const std::string& path, const std::string& file,
                                std::size_t at_least) {
  if (!value.is_array() || value.size() < at_least)
    throw InputError(file, path,
                     "expected an array of at least " + std::to_string(at_least) + " points, found " + describe(value));
  std::vector<Vec<Dim>> points;
  for (std::size_t k = 0; k < value.size(); ++k)
    points.push_back(as_vector<Dim>(value[k], path + "/" + std::to_string(k), file));
  return points;
}

}  // namespace impulse::scene
