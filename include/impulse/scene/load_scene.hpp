#pragma once
// Scene file (JSON) -> validated Settings. Throws InputError naming file, JSON path, what was
// expected and what was found.
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "impulse/scene/settings.hpp"

namespace impulse {

// Reads `path`, applies each override "/json/pointer=value" (value parsed as JSON, else taken
// as a string), then validates. A scene of another dimension than Dim is an error.
template <int Dim = 2>
Settings<Dim> load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// A scene of either dimension, as its "dimension" key says.
using AnySettings = std::variant<Settings<2>, Settings<3>>;
AnySettings load_any_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Validates an already parsed scene; `file` names it in messages.
template <int Dim = 2>
Settings<Dim> parse_scene(const nlohmann::json& scene, const std::string& file);

// The scene's "dimension": 2 (the default) or 3.
int scene_dimension(const nlohmann::json& scene, const std::string& file);

// The scene file, parsed, with the overrides applied.
nlohmann::json read_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

// Applies one "/json/pointer=value" override to a parsed scene.
void apply_override(nlohmann::json& scene, const std::string& assignment, const std::string& file);

}  // namespace impulse
