// Dam break against Martin & Moyce (1952): surge front Z = z/a against T = t sqrt(2g/a),
// T <= 3, both column sizes of the experiment. The front is the largest x of the fluid
// particles plus dp/2 (so Z = 1 at t = 0), recorded every step and interpolated in time.
//
// Numerical fronts run ahead of this experiment (the gate release delays it). Reported: the
// RMS relative error in Z raw, and after shifting the experiment by the best-fit dT in
// [0, 0.4]. Asserted: raw <= 20 %, shifted <= 3 % (docs/validation.md compares DualSPHysics on
// the same data).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "reference_csv.hpp"
#include "slab_scene.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

struct FrontHistory {
  std::vector<double> T, Z;
  double at(double t) const {  // linear interpolation; Z = 1 before release
    if (t <= T.front()) return 1.0;
    const auto it = std::lower_bound(T.begin(), T.end(), t);
    if (it == T.end()) return Z.back();
    const std::size_t k = static_cast<std::size_t>(it - T.begin());
    const double w = (t - T[k - 1]) / (T[k] - T[k - 1]);
    return Z[k - 1] + w * (Z[k] - Z[k - 1]);
  }
};

double rms_relative(const FrontHistory& sim, const std::vector<double>& T, const std::vector<double>& Z, double shift) {
  double sum = 0.0;
  for (std::size_t k = 0; k < T.size(); ++k) {
    const double e = (sim.at(T[k] - shift) - Z[k]) / Z[k];
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(T.size()));
}

// Runs to T = 3.2 and records the surge front (T, Z) at every step: the largest x of the fluid
// plus dp/2, over the column width a.
template <int Dim>
FrontHistory run_surge(Simulation<Dim>& sim, double a) {
  const double time_scale = std::sqrt(2.0 * 9.81 / a), dp = sim.settings().particle_spacing;
  FrontHistory front;
  auto record = [&] {
    double x = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid) x = std::max(x, p.position[i].x());
    front.T.push_back(sim.time() * time_scale);
    front.Z.push_back((x + 0.5 * dp) / a);
  };
  record();
  while (sim.time() * time_scale < 3.2) {
    sim.step();
    record();
  }
  return front;
}

// The scene's surge front at dp = a/30, with its own integrator or with `time` replaced, and
// the `extra` overrides.
void expect_front_follows_martin_moyce(const std::string& time_override, const std::vector<std::string>& extra = {}) {
  const double a = 0.05715;
  const double dp = a / 30.0;
  std::vector<std::string> overrides{"/particle_spacing=" + std::to_string(dp), "/time/end=0.17"};
  if (!time_override.empty()) overrides = {"/particle_spacing=" + std::to_string(dp), "/time=" + time_override};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const auto settings = validation::load(IMPULSE_SOURCE_DIR "/scenes/dam_break_2d.json", overrides);
  Simulation<2> sim(settings);
  const FrontHistory front = run_surge(sim, a);
  auto data = reference::read_reference_csv(IMPULSE_SOURCE_DIR "/tests/data/dambreak_martin_moyce1952_surge_front.csv");
  std::vector<double> T, Z;
  for (std::size_t k = 0; k < data["T_nondim"].size(); ++k) {
    const double t = std::stod(data["T_nondim"][k]);
    if (t > 3.0) continue;
    T.push_back(t);
    Z.push_back(std::stod(data["Z_nondim"][k]));
  }
  ASSERT_GE(T.size(), 8u);
  const double raw = rms_relative(front, T, Z, 0.0);
  double best = raw, best_shift = 0.0;
  for (double shift = 0.0; shift <= 0.4 + 1e-12; shift += 0.005) {
    const double e = rms_relative(front, T, Z, shift);
    if (e < best) best = e, best_shift = shift;
  }
  std::printf(
      "dam break, dp = a/30 (%zu fluid particles), %s%s, %lld steps: front RMS relative error %.2f %% raw, "
      "%.2f %% after shifting the experiment by dT = %.3f\n",
      sim.particles().count(Kind::fluid), time_override.empty() ? "the scene's integrator" : time_override.c_str(),
      extra.empty() ? "" : (", " + extra.front()).c_str(), static_cast<long long>(sim.step_count()), 100 * raw,
      100 * best, best_shift);
  for (std::size_t k = 0; k < T.size(); ++k)
    std::printf("  T = %.3f  Z_exp = %.3f  Z_sim = %.3f  Z_sim(T - dT) = %.3f\n", T[k], Z[k], front.at(T[k]),
                front.at(T[k] - best_shift));
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_EQ(sim.fluid_inside_walls(), 0u);
  EXPECT_LE(raw, 0.20);
  EXPECT_LE(best, 0.03);
}

}  // namespace

TEST(DamBreak, SurgeFrontAgainstMartinMoyce) { expect_front_follows_martin_moyce(""); }

// The predictor-corrector at CFL 0.2, a quarter of the scene's kick-drift-kick step: the same
// bounds, as the front does not depend on the scheme.
TEST(DamBreak, SurgeFrontWithThePredictorCorrectorAtCfl02) {
  expect_front_follows_martin_moyce(R"({"integrator": "predictor_corrector", "cfl": 0.2, "end": 0.17})");
}

// The pair terms in single precision (fluid/vector_rates.hpp): the same bounds, as rounding the
// pair terms to float (relative 6e-8) is far below the front's own error.
TEST(DamBreak, SurgeFrontWithSinglePrecisionPairTerms) {
  expect_front_follows_martin_moyce("", {"/limits/pair_precision=\"single\""});
}

// 3D reproduces 2D: the dam break as a slab periodic along z, as thin as the period allows
// (three neighbour reaches, 12 dp), at dp = a/15, gives the 2D front at the same spacing:
// both runs are the same flow, so the 3D kernel sums, neighbour list and periodic wrap are
// what is tested. Bound 1 % on the largest relative difference over T <= 3.
TEST(DamBreak, ThreeDimensionalSlabGivesTheTwoDimensionalFront) {
  const double a = 0.05715, dp = a / 15.0;
  const std::string file = IMPULSE_SOURCE_DIR "/scenes/dam_break_2d.json";
  const auto scene = read_scene_file(file, {"/particle_spacing=" + std::to_string(dp)});
  Simulation<2> plane(parse_scene<2>(scene, file));
  const FrontHistory flat = run_surge(plane, a);
  Simulation<3> slab(parse_scene<3>(validation::extruded(scene, 12 * dp), file));
  const FrontHistory thick = run_surge(slab, a);
  double largest = 0.0, at = 0.0;
  for (double T = 0.0; T <= 3.0 + 1e-12; T += 0.05) {
    const double difference = std::abs(thick.at(T) / flat.at(T) - 1.0);
    if (difference > largest) largest = difference, at = T;
  }
  std::printf(
      "dam break slab, dp = a/15: 2D %zu fluid particles, %lld steps; 3D %zu fluid particles, %lld steps; "
      "largest relative front difference %.3f %% at T = %.2f; Z(T = 3) %.4f (2D) and %.4f (3D)\n",
      plane.particles().count(Kind::fluid), static_cast<long long>(plane.step_count()),
      slab.particles().count(Kind::fluid), static_cast<long long>(slab.step_count()), 100 * largest, at, flat.at(3.0),
      thick.at(3.0));
  EXPECT_EQ(slab.removed_particles(), 0);
  EXPECT_EQ(slab.fluid_inside_walls(), 0u);
  EXPECT_LE(largest, 0.01);
}
