// The option tables (scene/options.hpp): each key maps to one value and back, the loader sets
// the table's value for each key and its fallback without one, and the key tables of
// docs/scene-format.md list exactly the table's keys and its fallback as the default.
#include "impulse/scene/options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "impulse/errors.hpp"
#include "impulse/scene/load_scene.hpp"
#include "minimal_scene.hpp"

using nlohmann::json;
using namespace impulse;

namespace {

using impulse::test_scenes::minimal_scene;

int option_count() {
  int count = 0;
  options::for_each_option([&](const auto&) { ++count; });
  return count;
}

// Every key of `option` written at `pointer` (in the minimal scene with `patch` merged in) loads as
// its value; without the key, the fallback.
template <class Value, std::size_t N, class Get>
void expect_loaded(const options::Option<Value, N>& option, const std::string& pointer, const json& patch, Get get) {
  const std::string key(option.key), section(option.section);
  EXPECT_TRUE(pointer.size() > key.size() &&
              pointer.compare(pointer.size() - key.size() - 1, std::string::npos, "/" + key) == 0)
      << pointer << " does not end in the option's key " << key;
  if (section.empty())
    EXPECT_EQ(pointer, "/" + key);
  else
    EXPECT_EQ(pointer.rfind("/" + section + "/", 0), 0u) << pointer << " is not under /" << section;
  json scene = minimal_scene();
  scene.merge_patch(patch);
  EXPECT_EQ(get(parse_scene(scene, "test.json")), option.fallback) << pointer << " absent";
  for (const auto& choice : option.choices) {
    scene[json::json_pointer(pointer)] = std::string(choice.key);
    EXPECT_EQ(get(parse_scene(scene, "test.json")), choice.value) << pointer << " = " << choice.key;
  }
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The lines under the "## " heading that names `section` ("## Top level" for the top level).
std::vector<std::string> section_of(const std::vector<std::string>& doc, const std::string& section) {
  const std::string heading = section.empty() ? "## Top level" : "## `" + section + "`";
  std::vector<std::string> lines;
  bool inside = false;
  for (const auto& line : doc) {
    if (line.rfind("## ", 0) == 0)
      inside = line.rfind(heading, 0) == 0;
    else if (inside)
      lines.push_back(line);
  }
  return lines;
}

// The cells of a table row, split at the '|' that are not escaped.
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t k = 1; k < row.size(); ++k) {
    if (row[k] == '|' && row[k - 1] != '\\') {
      const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += row[k];
    }
  }
  return cells;
}

}  // namespace

TEST(Options, EveryKeyMapsToOneValueAndBack) {
  options::for_each_option([](const auto& option) {
    EXPECT_FALSE(option.key.empty());
    EXPECT_NE(option.find(option.key_of(option.fallback)), nullptr) << option.key;
    EXPECT_EQ(option.find("no such key"), nullptr);
    std::set<std::string> keys;
    for (const auto& choice : option.choices) {
      ASSERT_NE(option.find(choice.key), nullptr) << option.key << ": " << choice.key;
      EXPECT_EQ(option.find(choice.key)->value, choice.value) << option.key << ": " << choice.key;
      EXPECT_EQ(option.key_of(choice.value), choice.key) << option.key;
      EXPECT_FALSE(choice.description.empty()) << option.key << ": " << choice.key;
      keys.emplace(choice.key);
    }
    EXPECT_EQ(keys.size(), option.choices.size()) << option.key;
    EXPECT_EQ(option.keys().size(), option.choices.size()) << option.key;
  });
}

TEST(Options, TheLoaderSetsEachKeysValue) {
  const json laminar = json::parse(R"({"viscosity": {"model": "laminar"}})");
  const json polyline = json::parse(R"({"walls": [{"polyline": [[0, 0], [1, 0]]}]})");
  const json coupled = json::parse(R"({"bodies": [{"name": "b", "box": {"min": [0.4, 0.45], "max": [0.5, 0.55]},
                                                   "motion": {"type": "coupled", "density": 500}}]})");
  int cases = 0;
  auto count = [&](auto&&... args) {
    expect_loaded(args...);
    ++cases;
  };
  count(options::kernel, "/kernel", json::object(), [](const Settings<2>& s) { return s.kernel; });
  count(options::boundary_pressure, "/boundary_pressure", json::object(),
        [](const Settings<2>& s) { return s.boundary_pressure; });
  count(options::viscosity_model, "/viscosity/model", json::object(), [](const Settings<2>& s) { return s.viscosity; });
  count(options::laminar_form, "/viscosity/laminar_form", laminar, [](const Settings<2>& s) { return s.laminar_form; });
  count(options::wall_velocity, "/viscosity/wall_velocity", laminar,
        [](const Settings<2>& s) { return s.mirrored_wall_velocity; });
  count(options::correction, "/viscosity/correction", laminar, [](const Settings<2>& s) { return s.correction; });
  count(options::density_filter, "/density_filter/type", json::object(),
        [](const Settings<2>& s) { return s.density_filter; });
  count(options::density_diffusion_form, "/density_filter/delta_sph_form", json::object(),
        [](const Settings<2>& s) { return s.density_diffusion_form; });
  count(options::integrator, "/time/integrator", json::object(), [](const Settings<2>& s) { return s.integrator; });
  count(options::solid_side, "/walls/0/solid_side", polyline,
        [](const Settings<2>& s) { return s.walls.at(0).solid_on_right; });
  count(options::constraint, "/bodies/0/motion/constraint", coupled,
        [](const Settings<2>& s) { return std::get<bodies::Coupled<2>>(s.bodies.at(0).motion).constraint; });
  count(options::compression, "/output/compression", json::object(),
        [](const Settings<2>& s) { return s.output.compression; });
  EXPECT_EQ(cases, option_count()) << "an option without a loader case";
}

TEST(Options, AnUnknownKeyListsTheTablesKeys) {
  json scene = minimal_scene();
  scene["time"]["integrator"] = "euler";
  try {
    parse_scene(scene, "test.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "test.json: /time/integrator: expected one of \"predictor_corrector\", \"verlet\", "
                 "\"kick_drift_kick\", found the string \"euler\"");
  }
}

TEST(Options, TheDocsListEachTablesKeysAndDefault) {
  const auto doc = lines_of(IMPULSE_SOURCE_DIR "/docs/scene-format.md");
  ASSERT_FALSE(doc.empty());
  const std::regex quoted("`\"([^\"`]*)\"`");
  int checked = 0;
  options::for_each_option([&](const auto& option) {
    const std::string key(option.key), section(option.section);
    std::vector<std::string> rows;
    for (const auto& line : section_of(doc, section))
      if (line.rfind("| `" + key + "` |", 0) == 0) rows.push_back(line);
    ASSERT_EQ(rows.size(), 1u) << "docs/scene-format.md: the rows of `" << key << "` in section \"" << section << "\"";
    const auto cells = cells_of(rows.front());
    ASSERT_GE(cells.size(), 4u) << rows.front();
    // | key | type | (unit |) default | meaning |
    EXPECT_EQ(cells[cells.size() - 2], "`\"" + std::string(option.key_of(option.fallback)) + "\"`") << key;
    std::set<std::string> listed;
    const std::string& meaning = cells.back();
    for (auto it = std::sregex_iterator(meaning.begin(), meaning.end(), quoted); it != std::sregex_iterator(); ++it)
      listed.insert((*it)[1]);
    const auto keys = option.keys();
    EXPECT_EQ(listed, std::set<std::string>(keys.begin(), keys.end())) << "docs/scene-format.md, `" << key << "`";
    ++checked;
  });
  EXPECT_EQ(checked, option_count());
}
