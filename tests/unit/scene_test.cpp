// Scene loading: a valid scene gives typed settings; each bad input gets a message naming the
// file, the JSON path, what was expected and what was found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../geometry/stl_files.hpp"
#include "impulse/boundaries/wall_leaks.hpp"
#include "impulse/errors.hpp"
#include "impulse/scene/geometry.hpp"
#include "impulse/scene/lattice.hpp"
#include "impulse/scene/load_scene.hpp"
#include "minimal_scene.hpp"

using nlohmann::json;
using namespace impulse;

namespace {

using impulse::test_scenes::minimal_scene;

std::string error_of(const json& scene) {
  try {
    parse_scene(scene, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Scene, MinimalSceneLoadsWithDefaults) {
  const auto s = parse_scene(minimal_scene(), "test.json");
  EXPECT_EQ(s.name, "tank");
  EXPECT_DOUBLE_EQ(s.particle_spacing, 0.02);
  EXPECT_DOUBLE_EQ(s.smoothing_length(), 0.026);
  EXPECT_EQ(s.kernel, KernelType::quadratic);
  EXPECT_NEAR(s.sound_speed, 10.0 * std::sqrt(9.81 * 0.4), 1e-12);
  EXPECT_EQ(s.integrator, IntegratorType::predictor_corrector);
  EXPECT_EQ(s.density_filter, DensityFilterType::shepard);
  EXPECT_EQ(s.density_filter_every, 30);
  EXPECT_DOUBLE_EQ(s.gravity.y(), -9.81);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].layers, 3);
}

TEST(Scene, LatticeFillsTheBoxAndWallsSurroundIt) {
  const auto s = parse_scene(minimal_scene(), "test.json");
  const auto walls = scene::wall_points(s);
  const auto fluid = scene::fluid_points(s, walls);
  EXPECT_EQ(fluid.position.size(), 50u * 20u);
  // bottom: 3 rows of 50 + 2*3 corner columns; sides: 2 * 3 columns of 30 rows
  EXPECT_EQ(walls.size(), 3u * 56u + 2u * 3u * 30u);
  double closest = 1e9;
  for (const auto& f : fluid.position)
    for (const auto& w : walls) closest = std::min(closest, (f - w).norm());
  EXPECT_NEAR(closest, 0.02, 1e-12);
}

TEST(Scene, OverridesGoThroughTheSameValidation) {
  json scene = minimal_scene();
  apply_override(scene, "/time/end=0.5", "test.json");
  apply_override(scene, "/kernel=wendland_c2", "test.json");  // not JSON: taken as a string
  const auto s = parse_scene(scene, "test.json");
  EXPECT_DOUBLE_EQ(s.end_time, 0.5);
  EXPECT_EQ(s.kernel, KernelType::wendland_c2);
  apply_override(scene, "/particle_spacing=-1", "test.json");
  EXPECT_EQ(error_of(scene), "test.json: /particle_spacing: expected a number > 0, found the number -1");
  EXPECT_THROW(apply_override(scene, "/nothing/here=1", "test.json"), InputError);
  EXPECT_THROW(apply_override(scene, "time/end=1", "test.json"), InputError);
}

struct BadInput {
  const char* name;
  const char* pointer;  // what to change (JSON pointer)
  const char* value;    // new value as JSON, or "DELETE"
  const char* message;  // the exact message
};

class SceneErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(SceneErrors, GiveTheExactMessage) {
  const BadInput& bad = GetParam();
  json scene = minimal_scene();
  const json::json_pointer ptr(bad.pointer);
  if (std::string(bad.value) == "DELETE")
    scene[ptr.parent_pointer()].erase(ptr.back());
  else
    scene[ptr] = json::parse(bad.value);
  EXPECT_EQ(error_of(scene), bad.message);
}

INSTANTIATE_TEST_SUITE_P(
    Table, SceneErrors,
    ::testing::Values(
        BadInput{"missing_dp", "/particle_spacing", "DELETE", "test.json: /particle_spacing: is required but missing"},
        BadInput{"zero_dp", "/particle_spacing", "0",
                 "test.json: /particle_spacing: expected a number > 0, found the number 0"},
        BadInput{"dp_string", "/particle_spacing", "\"fine\"",
                 "test.json: /particle_spacing: expected a number, found the string \"fine\""},
        BadInput{"negative_end", "/time/end", "-1",
                 "test.json: /time/end: expected an end time > 0 s, found the number -1"},
        BadInput{"typo", "/time/cfll", "0.3",
                 "test.json: /time/cfll: unknown key (a typo?); known keys here: cfl, end, fixed_dt, integrator"},
        BadInput{"kernel", "/kernel", "\"gauss\"",
                 "test.json: /kernel: expected one of \"quadratic\", \"cubic_spline\", \"wendland_c2\", found the "
                 "string \"gauss\""},
        BadInput{"fluid_outside", "/fluid/0/box/max", "[1.5, 0.4]",
                 "test.json: /fluid/0/box: fluid region lies (partly) outside the domain"},
        BadInput{"point_size", "/fluid/0/box/min", "[0]",
                 "test.json: /fluid/0/box/min: expected an array of 2 numbers, found the array [0]"},
        BadInput{"inverted_box", "/domain/max", "[-1, 0.6]",
                 "test.json: /domain: expected max > min in every coordinate, found min the array [0,0] and max the "
                 "array [-1,0.6]"},
        BadInput{"self_intersecting", "/fluid/0", R"({"polygon": [[0,0],[1,0.4],[1,0],[0,0.4]]})",
                 "test.json: /fluid/0/polygon: polygon intersects itself"},
        BadInput{"layers", "/walls/0/layers", "0",
                 "test.json: /walls/0/layers: expected an integer in [1, 10], found the number 0"},
        BadInput{"no_fluid", "/fluid", "[]",
                 "test.json: /fluid: expected a non-empty array of fluid regions, found the array []"},
        BadInput{"cfl", "/time/cfl", "2", "test.json: /time/cfl: expected a CFL number in (0, 1], found the number 2"},
        BadInput{"field", "/output/fields", "[\"velocity\", \"vorticty\"]",
                 "test.json: /output/fields/1: expected one of \"velocity\", \"pressure\", \"density\", \"id\", "
                 "\"vorticity\", found the string \"vorticty\""},
        BadInput{
            "compression", "/output/compression", "\"gzip\"",
            "test.json: /output/compression: expected one of \"lz4\", \"zlib\", \"none\", found the string \"gzip\""},
        BadInput{"alpha_with_laminar", "/viscosity", R"({"model": "laminar", "alpha": 0.1})",
                 "test.json: /viscosity/alpha: applies to the \"artificial\" model only, not to \"laminar\""},
        BadInput{
            "correction_with_artificial", "/viscosity", R"({"model": "artificial", "correction": "bonet_lok"})",
            "test.json: /viscosity/correction: \"bonet_lok\" corrects the laminar and SPS viscous terms, which the "
            "\"artificial\" model does not have; use \"bonet_lok_all\" to correct every gradient, or a laminar model"},
        BadInput{"correction_with_central", "/viscosity",
                 R"({"model": "laminar_sps", "laminar_form": "central", "correction": "bonet_lok_all"})",
                 "test.json: /viscosity/correction: the \"central\" laminar form conserves angular momentum without a "
                 "correction, and a corrected gradient would turn its pair force off the line between the particles; "
                 "use \"none\", or another \"laminar_form\""},
        BadInput{"weights_with_lo_shao", "/viscosity", R"({"model": "laminar", "isotropic_weights": true})",
                 "test.json: /viscosity/isotropic_weights: applies to the \"central\" laminar form only "
                 "(\"laminar_form\": \"central\")"},
        BadInput{"weights_not_bool", "/viscosity",
                 R"({"model": "laminar", "laminar_form": "central", "isotropic_weights": 1})",
                 "test.json: /viscosity/isotropic_weights: expected true or false, found the number 1"},
        BadInput{"bad_formula", "/fluid/0/velocity", R"(["-100*x", "100*(y"])",
                 "test.json: /fluid/0/velocity/1: cannot parse the formula \"100*(y\": Missing parenthesis (at "
                 "character 6; names available: x, y)"},
        BadInput{"dimension", "/dimension", "4", "test.json: /dimension: expected 2 or 3, found the number 4"},
        BadInput{"dimension_here", "/dimension", "3", "test.json: /dimension: expected a 2D scene here, found 3"},
        BadInput{"profile_times_order", "/output/free_surface", R"({"profile_times": [0.5, 0.2]})",
                 "test.json: /output/free_surface/profile_times/1: expected times >= 0 s in ascending order, found the "
                 "number 0.2"},
        BadInput{"free_surface_empty", "/output/free_surface", R"({"profile_spacing": 0.01})",
                 "test.json: /output/free_surface: expected \"profile_times\" or \"gauges\" (or both), found neither"},
        BadInput{"profile_range", "/output/free_surface",
                 R"({"gauges": [0.5], "profile_from": 0.8, "profile_to": 0.2})",
                 "test.json: /output/free_surface/profile_to: expected profile_to > profile_from (0.800000 m), found "
                 "0.200000 m"},
        BadInput{
            "grid_typo", "/output/vorticity_grid", R"({"times": [0.1], "spacng": 0.01})",
            "test.json: /output/vorticity_grid/spacng: unknown key (a typo?); known keys here: box, spacing, times"},
        BadInput{"single_on_scalar", "/limits", R"({"pair_passes": "scalar", "pair_precision": "single"})",
                 "test.json: /limits/pair_precision: \"single\" runs on the vector pair passes, found pair_passes = "
                 "\"scalar\""},
        BadInput{"tiny_region", "/fluid/0/box/max", "[0.001, 0.001]",
                 "test.json: /fluid: no fluid particle fits on the lattice at particle_spacing = 0.02 m"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

// Single-precision pair terms cover the models whose pair term needs only the pair; the others
// are refused with what the scene asked for.
TEST(Scene, SinglePrecisionPairTermsNameWhatTheyCover) {
  json scene = minimal_scene();
  scene["limits"] = json::parse(R"({"pair_precision": "single"})");
  EXPECT_EQ(error_of(scene), "(no error)");
  scene["viscosity"] = json::parse(R"({"model": "laminar_sps"})");
  EXPECT_EQ(error_of(scene),
            "test.json: /limits/pair_precision: \"single\" covers artificial viscosity and the laminar model in the "
            "\"central\" form or the uncorrected \"lo_shao\" form, found viscosity \"laminar_sps\", laminar_form "
            "\"lo_shao\", correction \"none\"");
}

// A period spans at least three neighbour reaches, kernel support (2h) + skin: at h = 0.026 m and
// 1 m along x, a skin of 10 h passes (3 x 12 h = 0.936 m), one of 20 h does not (1.716 m).
TEST(Scene, PeriodicAxisSpansThreeNeighbourReaches) {
  json scene = minimal_scene();
  scene["periodic"] = {"x"};
  scene["limits"] = {{"neighbour_skin", 10}};
  EXPECT_EQ(error_of(scene), "(no error)");
  scene["limits"]["neighbour_skin"] = 20;
  EXPECT_EQ(error_of(scene),
            "test.json: /periodic/0: the domain is too short along a periodic axis: it must be at "
            "least 3 neighbour reaches, kernel support + skin (1.716000 m)");
}

// Along a periodic axis a tank has no side walls: it must span the period, and its floor then
// closes on itself (one row per layer, as long as the period, no corner columns).
TEST(Scene, PeriodicTankSpansThePeriod) {
  json scene = minimal_scene();
  scene["periodic"] = {"x"};
  const auto s = parse_scene(scene, "test.json");
  EXPECT_EQ(scene::wall_points(s).size(), 3u * 50u);
  scene["walls"][0]["tank"]["max"][0] = 0.9;
  EXPECT_EQ(error_of(scene),
            "test.json: /walls/0/tank: along the periodic axis x a tank has no side walls and must span the domain "
            "(0.000000 to 1.000000 m), found 0.000000 to 0.900000 m");
  scene["periodic"] = {"y"};
  scene["walls"][0]["tank"]["max"][0] = 1.0;
  scene["domain"]["max"][1] = 0.6;
  EXPECT_EQ(error_of(scene), "test.json: /walls/0/tank: a tank has a floor across y, which cannot be periodic");
}

// The minimal scene extruded 0.2 m along z: the same lattice in every z row, walls on four sides.
json minimal_scene_3d() {
  json scene = minimal_scene();
  scene["dimension"] = 3;
  scene["domain"] = json::parse(R"({"min": [0, 0, 0], "max": [1, 0.6, 0.2]})");
  scene["fluid"][0]["box"] = json::parse(R"({"min": [0, 0, 0], "max": [1, 0.4, 0.2]})");
  scene["walls"][0]["tank"] = scene["domain"];
  return scene;
}

std::string error_of_3d(const json& scene) {
  try {
    parse_scene<3>(scene, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scene3d, LatticeFillsTheBoxAndWallsSurroundIt) {
  const auto s = parse_scene<3>(minimal_scene_3d(), "test.json");
  EXPECT_DOUBLE_EQ(s.gravity.y(), -9.81);
  const auto walls = scene::wall_points(s);
  const auto fluid = scene::fluid_points(s, walls);
  EXPECT_EQ(fluid.position.size(), 50u * 20u * 10u);
  // floor: 3 layers of 56 x 16 (the side walls' layers included); x walls: 2 x 3 layers of 30
  // rows by 16 (over the z walls' layers); z walls: 2 x 3 layers of 30 rows by 50.
  EXPECT_EQ(walls.size(), 3u * 56u * 16u + 2u * 3u * 30u * 16u + 2u * 3u * 30u * 50u);
  EXPECT_EQ(scene::keep_apart(walls, 0.5 * s.particle_spacing).size(), walls.size()) << "a wall point is made twice";
  double closest = 1e9;
  for (const auto& f : fluid.position)
    for (const auto& w : walls) closest = std::min(closest, (f - w).norm());
  EXPECT_NEAR(closest, 0.02, 1e-12);
  // Periodic along z: no z walls, the floor spans the period.
  json scene = minimal_scene_3d();
  scene["periodic"] = {"z"};
  scene["domain"]["max"][2] = 0.4;  // three neighbour reaches
  scene["fluid"][0]["box"]["max"][2] = 0.4;
  scene["walls"][0]["tank"]["max"][2] = 0.4;
  const auto slab = parse_scene<3>(scene, "test.json");
  EXPECT_EQ(scene::wall_points(slab).size(), 3u * 56u * 20u + 2u * 3u * 30u * 20u);
}

// A body that spans the period of a slab stands for an infinite prism: it may turn about the
// periodic axis only, so a free coupled box is refused with what to set, and one held to the
// x-y plane (or without rotation) is taken. A body longer than the period cannot start inside
// the domain.
TEST(Scene3d, BodySpanningThePeriodTurnsOnlyAboutIt) {
  json scene = minimal_scene_3d();
  scene["periodic"] = {"z"};
  scene["domain"]["max"][2] = 0.4;
  scene["fluid"][0]["box"]["max"][2] = 0.4;
  scene["walls"][0]["tank"]["max"][2] = 0.4;
  scene["bodies"] = json::parse(R"([{"name": "box", "box": {"min": [0.4, 0.3, 0.0], "max": [0.6, 0.5, 0.4]},
                                     "motion": {"type": "coupled", "density": 500}}])");
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /bodies/0: the body spans the period along the periodic axis z (0.400000 m of 0.400000 m), "
            "so it may only turn about that axis, and its motion turns it about another: give it \"constraint\": "
            "\"xy_plane\" or \"rotation\": false");
  scene["bodies"][0]["motion"]["constraint"] = "xy_plane";
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  const auto s = parse_scene<3>(scene, "test.json");
  const auto& coupled = std::get<bodies::Coupled<3>>(s.bodies[0].motion);
  EXPECT_EQ(coupled.linear_factor(), Vec<3>(1.0, 1.0, 0.0));
  EXPECT_EQ(coupled.angular_factor(), Vec<3>(0.0, 0.0, 1.0));
  scene["bodies"][0]["motion"].erase("constraint");
  scene["bodies"][0]["motion"]["rotation"] = false;
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  // Shorter than the period less dp, it may turn freely.
  scene["bodies"][0]["motion"].erase("rotation");
  scene["bodies"][0]["box"]["max"][2] = 0.3;
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  scene["bodies"][0]["box"]["max"][2] = 0.45;
  EXPECT_EQ(error_of_3d(scene), "test.json: /bodies/0: the body lies (partly) outside the domain");
}

// A sphere of fluid: the lattice points inside it, as many as its volume holds cells (to the
// surface's share of half-filled cells, about 3 dp / r = 10 % here) and none outside.
TEST(Scene3d, SphereRegionHoldsItsVolume) {
  json scene = minimal_scene_3d();
  scene["fluid"][0] = json::parse(R"({"sphere": {"center": [0.5, 0.3, 0.1], "radius": 0.08}})");
  const auto s = parse_scene<3>(scene, "test.json");
  const auto fluid = scene::fluid_points(s, scene::wall_points(s));
  const double cells = 4.0 / 3.0 * pi * std::pow(0.08 / 0.02, 3);
  EXPECT_NEAR(static_cast<double>(fluid.position.size()), cells, 0.1 * cells);
  for (const auto& x : fluid.position) EXPECT_LE((x - Vec<3>(0.5, 0.3, 0.1)).norm(), 0.08 + 1e-12);
}

// A block (a solid box) in the 3D tank: its layers lie inside its faces on its own lattice,
// no fluid point inside it or within dp/2 of its layers, and the fluid keeps dp from them.
TEST(Scene3d, BlockWallHasLayersInsideItsFaces) {
  json scene = minimal_scene_3d();
  scene["walls"].push_back(json::parse(R"({"box": {"min": [0.4, 0, 0.04], "max": [0.6, 0.12, 0.16]}, "layers": 2})"));
  const auto s = parse_scene<3>(scene, "test.json");
  const auto walls = scene::wall_points(s);
  // Tank as before; block 10 x 6 x 6 cells, all but the 6 x 2 x 2 core within 2 cells of a face.
  const std::size_t tank = 3u * 56u * 16u + 2u * 3u * 30u * 16u + 2u * 3u * 30u * 50u;
  EXPECT_EQ(walls.size(), tank + 10u * 6u * 6u - 6u * 2u * 2u);
  const auto fluid = scene::fluid_points(s, walls);
  double closest = 1e9;
  for (const auto& f : fluid.position) {
    EXPECT_FALSE(s.walls[1].block->contains(f)) << f.transpose();
    for (std::size_t w = tank; w < walls.size(); ++w) closest = std::min(closest, (f - walls[w]).norm());
  }
  EXPECT_NEAR(closest, 0.02, 1e-12);
  // The block's faces lie on the fluid lattice's cell faces: exactly its 10 x 6 x 6 cells are left out.
  EXPECT_EQ(fluid.position.size(), 50u * 20u * 10u - 10u * 6u * 6u);
}

// Walls and fluid from STL files: a box given as an STL surface makes the same lattice points
// as the built-in box when its faces lie on the lattice's cell faces (here they do), so each
// STL result is checked point for point against the built-in one.
std::vector<Vec<3>> sorted(std::vector<Vec<3>> points) {
  std::sort(points.begin(), points.end(), [](const Vec<3>& a, const Vec<3>& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return points;
}

std::string stl_file(const std::string& name, const geometry::SurfaceMesh& mesh) {
  const auto dir = std::filesystem::path(IMPULSE_BINARY_DIR) / "test_stl";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  test_stl::write_ascii_stl(path, mesh);
  return path;
}

TEST(Scene3d, StlWallAndFluidMakeTheBuiltInBoxesPoints) {
  const Vec<3> lo(0.4, 0.0, 0.04), hi(0.6, 0.12, 0.16);
  json with_box = minimal_scene_3d();
  with_box["walls"].push_back(
      {{"box", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}}, {"layers", 2}});
  json with_stl = minimal_scene_3d();
  with_stl["walls"].push_back({{"stl", stl_file("block.stl", test_stl::box_mesh(lo, hi))}, {"layers", 2}});
  const auto box = parse_scene<3>(with_box, "test.json"), stl = parse_scene<3>(with_stl, "test.json");
  const auto box_walls = scene::wall_points(box), stl_walls = scene::wall_points(stl);
  ASSERT_EQ(stl_walls.size(), box_walls.size());
  const auto a = sorted(box_walls), b = sorted(stl_walls);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_LT((a[i] - b[i]).norm(), 1e-12) << a[i].transpose();
  const auto box_fluid = scene::fluid_points(box, box_walls).position;
  EXPECT_EQ(sorted(scene::fluid_points(stl, stl_walls).position), sorted(box_fluid));
  // The leak check counts a point inside the STL wall beyond its first row, as the block's.
  for (const Vec<3>& x : {Vec<3>(0.5, 0.06, 0.1), Vec<3>(0.41, 0.06, 0.1), Vec<3>(0.395, 0.06, 0.1)})
    EXPECT_EQ(boundaries::inside_wall<3>(stl.walls[1], stl.periodic, 0.02, x),
              boundaries::inside_wall<3>(box.walls[1], box.periodic, 0.02, x))
        << x.transpose();

  json fluid_stl = minimal_scene_3d();
  fluid_stl["fluid"][0] = {
      {"stl", {{"file", stl_file("water_mm.stl", test_stl::box_mesh(1000.0 * lo, 1000.0 * hi))}, {"scale", 0.001}}}};
  json fluid_box = minimal_scene_3d();
  fluid_box["fluid"][0] = with_box["walls"][1];
  fluid_box["fluid"][0].erase("layers");
  const auto water_stl = parse_scene<3>(fluid_stl, "test.json"), water_box = parse_scene<3>(fluid_box, "test.json");
  const auto from_stl = scene::fluid_points(water_stl, scene::wall_points(water_stl)).position;
  EXPECT_EQ(from_stl.size(), 10u * 6u * 6u);
  EXPECT_EQ(sorted(from_stl), sorted(scene::fluid_points(water_box, scene::wall_points(water_box)).position));
}

// An STL wall's layers only where fluid can come: a block 15 x 10 x 10 cells in the tank's corner,
// resting on the floor, against the wall at x = 0 and across the tank in z, is open to the fluid
// only through its top and its side at x = 0.3 m. Its layers (within 2 dp of its surface) are kept
// where they lie within 3 cells of the open space: counted along the axes (the open space's
// nearest point is straight above or beside), the points 3 or fewer rows below the top or inside
// the open side. The others lie behind its base and its faces against the tank, and every one of
// them is more than the 2 layers' depth from every fluid point.
TEST(Scene3d, StlWallKeepsOnlyTheLayersFluidCanReach) {
  const double dp = 0.02;
  json scene = minimal_scene_3d();
  const auto tank = scene::wall_points(parse_scene<3>(scene, "test.json"));
  scene["walls"].push_back(
      {{"stl", stl_file("corner_block.stl", test_stl::box_mesh(Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.3, 0.2, 0.2)))},
       {"layers", 2}});
  const auto s = parse_scene<3>(scene, "test.json");
  const auto walls = scene::wall_points(s);
  std::vector<Vec<3>> expected, behind;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const bool layer = i < 2 || i >= 13 || j < 2 || j >= 8 || k < 2 || k >= 8;
        const Vec<3> x = dp * (Vec<3>(i, j, k) + Vec<3>::Constant(0.5));
        if (layer) (j >= 7 || i >= 12 ? expected : behind).push_back(x);
      }
  ASSERT_EQ(walls.size(), tank.size() + expected.size());
  const std::vector<Vec<3>> block(walls.begin() + static_cast<std::ptrdiff_t>(tank.size()), walls.end());
  const auto a = sorted(block), b = sorted(expected);
  for (std::size_t n = 0; n < a.size(); ++n) ASSERT_LT((a[n] - b[n]).norm(), 1e-12) << b[n].transpose();
  const auto fluid = scene::fluid_points(s, walls).position;
  ASSERT_FALSE(fluid.empty());
  ASSERT_FALSE(behind.empty());
  for (const auto& x : behind)
    for (const auto& f : fluid) ASSERT_GT((x - f).norm(), 2.0 * dp) << x.transpose();
}

// A prism (a 2D polygon extruded along z) is the same closed surface as its STL file: as a fluid
// region the box's points; a self-intersecting polygon is refused.
TEST(Scene3d, PrismsAreClosedSurfacesToo) {
  json prism = minimal_scene_3d(), box = minimal_scene_3d();
  prism["fluid"][0] = json::parse(R"({"prism": {"polygon": [[0.4, 0], [0.6, 0], [0.6, 0.12], [0.4, 0.12]],
                                                "z": [0.04, 0.16]}})");
  box["fluid"][0] = json::parse(R"({"box": {"min": [0.4, 0, 0.04], "max": [0.6, 0.12, 0.16]}})");
  const auto a = parse_scene<3>(prism, "test.json"), b = parse_scene<3>(box, "test.json");
  const auto from_prism = scene::fluid_points(a, scene::wall_points(a)).position;
  EXPECT_EQ(from_prism.size(), 10u * 6u * 6u);
  EXPECT_EQ(sorted(from_prism), sorted(scene::fluid_points(b, scene::wall_points(b)).position));
  prism["fluid"][0]["prism"]["polygon"] = json::parse("[[0.4, 0], [0.6, 0.12], [0.6, 0], [0.4, 0.12]]");
  EXPECT_EQ(error_of_3d(prism), "test.json: /fluid/0/prism/polygon: the polygon intersects itself");
  prism["fluid"][0]["prism"]["polygon"] = json::parse("[[0.4, 0], [0.6, 0], [0.6, 0.12]]");
  prism["fluid"][0]["prism"]["z"] = json::parse("[0.16, 0.04]");
  EXPECT_EQ(error_of_3d(prism),
            "test.json: /fluid/0/prism/z: expected [z0, z1] with z1 > z0, found the array [0.16,0.04]");
}

TEST(Scene3d, StlErrorsNameTheFileAndTheKey) {
  geometry::SurfaceMesh open = test_stl::box_mesh(Vec<3>(0.4, 0.0, 0.04), Vec<3>(0.6, 0.12, 0.16));
  open.triangles.pop_back();
  const std::string path = stl_file("open_block.stl", open);
  json scene = minimal_scene_3d();
  scene["walls"].push_back({{"stl", path}});
  EXPECT_EQ(error_of_3d(scene).find("test.json: /walls/1/stl: the STL file \"" + path +
                                    "\" is not the surface of a solid: it is not closed: 3 edges belong to one "
                                    "triangle only"),
            0u)
      << error_of_3d(scene);
  scene = minimal_scene_3d();
  scene["fluid"][0] = {{"stl", {{"file", "no_such.stl"}, {"scale", -1}}}};
  EXPECT_EQ(error_of_3d(scene), "test.json: /fluid/0/stl/scale: expected a number > 0, found the number -1");
  scene["fluid"][0]["stl"].erase("scale");
  EXPECT_EQ(error_of_3d(scene), "test.json: /fluid/0/stl: cannot open the STL file \"no_such.stl\"");
  scene = minimal_scene_3d();
  scene["fluid"][0] = {
      {"stl", stl_file("outside.stl", test_stl::box_mesh(Vec<3>(0.8, 0.1, 0.1), Vec<3>(1.2, 0.2, 0.15)))}};
  EXPECT_NE(error_of_3d(scene).find("test.json: /fluid/0/stl: fluid region lies (partly) outside the domain"),
            std::string::npos)
      << error_of_3d(scene);
  json flat = minimal_scene();
  flat["walls"].push_back({{"stl", path}});
  EXPECT_EQ(error_of(flat).find("test.json: /walls/1: expected exactly one of \"tank\", \"box\" or \"polyline\""), 0u)
      << error_of(flat);
}

// A body from an STL file: a coupled body that turns needs its principal axes along the scene's.
TEST(Scene3d, StlBodiesTakeTheirMassPropertiesFromTheMesh) {
  geometry::SurfaceMesh turned = test_stl::box_mesh(Vec<3>(-0.05, -0.03, -0.04), Vec<3>(0.05, 0.03, 0.04));
  const Mat<3> R = Eigen::AngleAxisd(0.3, Vec<3>::UnitZ()).toRotationMatrix();
  for (auto& v : turned.vertices) v = Vec<3>(0.5, 0.5, 0.1) + R * v;
  json scene = minimal_scene_3d();
  scene["bodies"] = {{{"name", "block"},
                      {"stl", stl_file("turned_block.stl", turned)},
                      {"motion", {{"type", "coupled"}, {"density", 500}}}}};
  EXPECT_EQ(error_of_3d(scene).find("test.json: /bodies/0/stl: a coupled body that turns needs the scene's axes as "
                                    "its principal axes of inertia"),
            0u)
      << error_of_3d(scene);
  scene["bodies"][0]["motion"]["rotation"] = false;
  const auto s = parse_scene<3>(scene, "test.json");
  const auto& coupled = std::get<bodies::Coupled<3>>(s.bodies[0].motion);
  // STL files hold single-precision coordinates: relative errors of a few 1e-7.
  EXPECT_NEAR(coupled.mass / (500.0 * 0.1 * 0.06 * 0.08), 1.0, 1e-6);
  EXPECT_TRUE(bodies::centroid(s.bodies[0].shape).isApprox(Vec<3>(0.5, 0.5, 0.1), 1e-6));
}

TEST(Scene3d, TwoDimensionalKeysAreRefusedWithAMessage) {
  json scene = minimal_scene_3d();
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  scene["walls"][0] = json::parse(R"({"polyline": [[0, 0], [1, 0]]})");
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /walls/0: expected exactly one of \"tank\", \"box\", \"stl\" or \"prism\", found the object "
            "{\"polyline\":[[0,0],[1,0]]}");
  scene = minimal_scene_3d();
  scene["bodies"] = json::parse(R"([{"name": "ball", "circle": {"center": [0.5, 0.5], "radius": 0.05}}])");
  EXPECT_EQ(
      error_of_3d(scene),
      "test.json: /bodies/0: expected exactly one of \"box\", \"sphere\", \"cylinder\" (its axis along z), "
      "\"stl\" or \"prism\", found the object {\"circle\":{\"center\":[0.5,0.5],\"radius\":0.05},\"name\":\"ball\"}");
  scene["bodies"] = json::parse(
      R"([{"name": "ball", "sphere": {"center": [0.5, 0.5, 0.1], "radius": 0.05}, "motion": {"type": "table"}}])");
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /bodies/0/motion: a motion table needs a time column \"t\" with at least 2 entries");
  scene["bodies"][0]["motion"] = json::parse(R"({"type": "table", "t": [0, 1], "angle": [0, 1]})");
  EXPECT_EQ(error_of_3d(scene).find("test.json: /bodies/0/motion/angle: unknown key"), 0u) << error_of_3d(scene);
  scene["bodies"][0]["motion"] = json::parse(R"({"type": "coupled", "density": 900, "slide_along": [1, -1, 0]})");
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  scene["bodies"][0]["motion"]["rotation"] = true;
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /bodies/0/motion/rotation: a body on a slider does not turn; leave \"rotation\" out or set "
            "it false");
  scene["bodies"][0]["motion"].erase("rotation");
  scene["bodies"][0]["motion"]["slide_along"] = json::parse("[0, 0, 0]");
  EXPECT_EQ(error_of_3d(scene), "test.json: /bodies/0/motion/slide_along: expected a direction, found the zero vector");
  scene["bodies"][0]["motion"].erase("slide_along");
  scene["bodies"][0]["motion"]["hinge"] = json::parse(R"({"pivot": [0.5, 0.56, 0.1], "axis": [0, 0, 2]})");
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  EXPECT_TRUE(std::get<bodies::Coupled<3>>(parse_scene<3>(scene, "test.json").bodies[0].motion)
                  .hinge->axis.isApprox(Vec<3>::UnitZ()));
  scene["bodies"][0]["motion"]["rotation"] = false;
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /bodies/0/motion/rotation: a hinged body turns about its hinge; leave \"rotation\" out or set "
            "it true");
  scene["bodies"][0]["motion"].erase("rotation");
  scene["bodies"][0]["motion"]["slide_along"] = json::parse("[1, 0, 0]");
  EXPECT_EQ(error_of_3d(scene), "test.json: /bodies/0/motion/hinge: a body is either on a slider or hinged, not both");
  scene["bodies"][0]["motion"].erase("slide_along");
  scene["bodies"][0]["motion"]["hinge"]["axis"] = json::parse("[0, 0, 0]");
  EXPECT_EQ(error_of_3d(scene), "test.json: /bodies/0/motion/hinge/axis: expected a direction, found the zero vector");
  scene = minimal_scene_3d();
  scene["output"]["pressure_probes"] = json::parse(R"({"points": [[0.5, 0.1, 0.1]]})");
  scene["output"]["free_surface"] = json::parse(R"({"gauges": [[0.5, 0.1]]})");
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  scene["output"]["free_surface"]["profile_times"] = json::parse("[0.1]");
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /output/free_surface/profile_times: profiles are 2D only so far; a 3D scene can have gauges");
  scene = minimal_scene_3d();
  scene["output"]["vorticity_grid"] = json::parse(R"({"times": [0.1]})");
  EXPECT_EQ(error_of_3d(scene), "(no error)");
  scene["output"]["vorticity_grid"]["spacing"] = 1e-4;  // 1e4 x 6e3 x 2e3 nodes
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /output/vorticity_grid/spacing: expected at most 20000 grid nodes along an axis and 1e8 in "
            "all, found spacing the number 0.0001");
  scene["output"]["vorticity_grid"].erase("spacing");
  scene["output"]["still_water_level"] = 0.4;
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /output/still_water_level: this output is 2D only so far; a 3D scene cannot ask for it");
  scene = minimal_scene_3d();
  scene["fluid"][0]["velocity"] = json::parse(R"([0, 0])");
  EXPECT_EQ(error_of_3d(scene),
            "test.json: /fluid/0/velocity: expected [u, v, w], each a number or a formula of x, y and z, found the "
            "array [0,0]");
  scene["fluid"][0]["velocity"] = json::parse(R"([0, 0, "z*"])");
  EXPECT_NE(error_of_3d(scene).find("names available: x, y, z"), std::string::npos) << error_of_3d(scene);
}

TEST(Scene, FileErrorsNameTheFile) {
  try {
    load_scene("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.json: cannot open the scene file");
  }
  const std::string path = testing::TempDir() + "broken.json";
  std::ofstream(path) << "{ \"name\": ";
  try {
    load_scene(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(Geometry, PolygonPredicates) {
  const std::vector<scene::Point> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(scene::point_in_polygon({0.5, 0.5}, square));
  EXPECT_FALSE(scene::point_in_polygon({1.5, 0.5}, square));
  EXPECT_FALSE(scene::polygon_self_intersects(square));
  EXPECT_TRUE(scene::polygon_self_intersects({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
}
