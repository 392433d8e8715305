#include "impulse/scene/json_reader.hpp"

#include <cmath>

namespace impulse::scene {

std::string describe(const json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "the boolean " + text;
    case json::value_t::string:
      return "the string " + text;
    case json::value_t::array:
      return "the array " + text;
    case json::value_t::object:
      return "the object " + text;
    case json::value_t::discarded:
      return "nothing";
    default:
      return "the number " + text;
  }
}

double as_number(const json& value, const std::string& path, const std::string& file) {
  if (!value.is_number()) throw InputError(file, path, "expected a number, found " + describe(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(file, path, "expected a finite number, found " + describe(value));
  return x;
}

JsonObject::JsonObject(const json& value, std::string path, std::string file)
    : value_(value), path_(std::move(path)), file_(std::move(file)) {
  if (!value_.is_object())
    throw InputError(file_, path_.empty() ? "/" : path_, "expected an object, found " + describe(value_));
}

bool JsonObject::has(const std::string& key) {
  known_.insert(key);
  return value_.contains(key);
}

const json& JsonObject::at(const std::string& key) {
  if (!has(key)) fail(key, "is required but missing");
  return value_.at(key);
}

void JsonObject::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, path_of(key), message);
}

double JsonObject::number(const std::string& key) { return as_number(at(key), path_of(key), file_); }

double JsonObject::number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

double JsonObject::positive(const std::string& key) {
  const double x = number(key);
  if (!(x > 0.0)) fail(key, "expected a number > 0, found " + describe(value_.at(key)));
  return x;
}

double JsonObject::positive(const std::string& key, double fallback) { return has(key) ? positive(key) : fallback; }

int JsonObject::integer(const std::string& key, int fallback, int lowest, int highest) {
  if (!has(key)) return fallback;
  const json& v = at(key);
  const std::string range = "an integer in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]";
  if (!v.is_number_integer()) fail(key, "expected " + range + ", found " + describe(v));
  const auto x = v.get<long long>();
  if (x < lowest || x > highest) fail(key, "expected " + range + ", found " + describe(v));
  return static_cast<int>(x);
}

bool JsonObject::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const json& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false, found " + describe(v));
  return v.get<bool>();
}

std::string JsonObject::string(const std::string& key) {
  const json& v = at(key);
  if (!v.is_string()) fail(key, "expected a string, found " + describe(v));
  return v.get<std::string>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

std::string JsonObject::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
  const std::string found = string(key, fallback);
  for (const auto& a : allowed)
    if (a == found) return found;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  fail(key, "expected one of " + list + ", found " + describe(json(found)));
}

JsonObject JsonObject::object(const std::string& key) { return JsonObject(at(key), path_of(key), file_); }

void JsonObject::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    const std::string& key = it.key();
    if (known_.count(key) || key.rfind("_comment", 0) == 0) continue;
    std::string known;
    for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
    fail(key, "unknown key (a typo?)" + (known.empty() ? std::string() : "; known keys here: " + known));
  }
}

}  // namespace impulse::scene
