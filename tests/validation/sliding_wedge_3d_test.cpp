// A 3D landslide (scenes/sliding_wedge_3d.json): Heinrich's wedge, a body from an STL file,
// sliding down a slope from an STL file across a flume with side walls. Its wave on the centre
// line must be the 2D scene's at the same spacing: the RMS difference of the free surface along
// the flume at t = 0.5 s no larger than the 2D scene's own discretisation error there
// (Richardson's estimate from its runs at dp, dp/2 and dp/4); t = 1 s is reported. No fluid particle may end
// inside the wedge or a wall. (Heinrich's crest and trough are the 2D test's, at the paper's dp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

constexpr double x_from = 0.45, x_to = 4.38, x_step = 0.02;  // along the flume, m
constexpr double centre_line = 0.16;                         // z, m
const std::vector<double> times{0.5, 1.0};                   // s
// At 1 s, as the wedge reaches the bottom, the 2D scene itself does not converge near it (the RMS
// differences grow from dp/2 to dp/4), so it gives no error estimate there to hold 3D to.
constexpr double asserted_until = 0.5;  // s

// The surface (m above the bottom, fluid fraction 1/2) at x_from, x_from + x_step, ... at each time.
template <int Dim, class Surface>
std::vector<std::vector<double>> profiles(Simulation<Dim>& sim, Surface&& surface_at) {
  std::vector<std::vector<double>> out;
  for (const double t : times) {
    while (sim.time() < t - 1e-12) sim.step();
    const diagnostics::FluidSampler<Dim> sampler(sim.particles(), sim.settings().smoothing_kernel());
    std::vector<double> row;
    for (double x = x_from; x <= x_to + 1e-9; x += x_step) row.push_back(surface_at(sampler, x));
    out.push_back(row);
    EXPECT_EQ(sim.fluid_inside_bodies(), 0u) << "t = " << sim.time();
    EXPECT_EQ(sim.fluid_inside_walls(), 0u) << "t = " << sim.time();
  }
  return out;
}

std::vector<std::vector<double>> profiles_2d(double dp) {
  auto settings = validation::load<2>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_2d.json",
                                      {"/particle_spacing=" + std::to_string(dp)});
  Simulation<2> sim(settings);
  return profiles(sim, [](const diagnostics::FluidSampler<2>& s, double x) { return s.surface_by_fluid_fraction(x); });
}

// |a - b| over the points where both see water: its largest value (and where), and its RMS.
struct Difference {
  double largest = 0.0, at = x_from, rms = 0.0;
};
Difference difference(const std::vector<double>& a, const std::vector<double>& b) {
  Difference d;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!std::isfinite(a[k]) || !std::isfinite(b[k])) continue;
    const double e = std::abs(a[k] - b[k]);
    if (e > d.largest) d.largest = e, d.at = x_from + static_cast<double>(k) * x_step;
    d.rms += e * e;
    ++n;
  }
  d.rms = std::sqrt(d.rms / n);
  return d;
}

std::pair<double, double> extremes(const std::vector<double>& profile) {
  double highest = -1e9, lowest = 1e9;
  for (const double y : profile)
    if (std::isfinite(y)) highest = std::max(highest, y), lowest = std::min(lowest, y);
  return {highest, lowest};
}

}  // namespace

TEST(SlidingWedge3d, CentreLineFollowsTheTwoDimensionalWave) {
  const auto settings = validation::load<3>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_3d.json");
  const double dp = settings.particle_spacing;
  Simulation<3> sim(settings);
  const auto three = profiles(sim, [](const diagnostics::FluidSampler<3>& s, double x) {
    return s.surface_by_fluid_fraction(Vec<2>(x, centre_line));
  });
  const auto coarse = profiles_2d(dp), fine = profiles_2d(0.5 * dp), finest = profiles_2d(0.25 * dp);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const Difference against_2d = difference(three[k], coarse[k]);
    // The 2D scene's error at dp, by Richardson's estimate from its runs at dp, dp/2 and dp/4 (RMS
    // over the profile): the observed order p from the ratio of the successive differences, then
    // e(dp) = |u(dp) - u(dp/2)| / (1 - 2^-p).
    const Difference step_coarse = difference(coarse[k], fine[k]), step_fine = difference(fine[k], finest[k]);
    const double order = std::log2(step_coarse.rms / step_fine.rms);
    const double error_2d = step_coarse.rms / (1.0 - std::pow(2.0, -order));
    std::printf(
        "t = %.1f s, dp = %.3f m: centre line against 2D: RMS %.4f m, largest %.4f m (x = %.2f m); 2D at dp against "
        "dp/2: RMS %.4f m, largest %.4f m (x = %.2f m); dp/2 against dp/4: RMS %.4f m, largest %.4f m (x = %.2f m); "
        "observed order %.2f, 2D error at dp %.4f m (RMS)\n",
        times[k], dp, against_2d.rms, against_2d.largest, against_2d.at, step_coarse.rms, step_coarse.largest,
        step_coarse.at, step_fine.rms, step_fine.largest, step_fine.at, order, error_2d);
    const auto e3 = extremes(three[k]), e2 = extremes(coarse[k]), e1 = extremes(fine[k]), e0 = extremes(finest[k]);
    std::printf(
        "  highest / lowest surface: 3D %.4f / %.4f m; 2D at dp %.4f / %.4f, dp/2 %.4f / %.4f, dp/4 %.4f / %.4f m\n",
        e3.first, e3.second, e2.first, e2.second, e1.first, e1.second, e0.first, e0.second);
    if (times[k] > asserted_until) continue;  // reported only (docs/validation.md)
    EXPECT_GT(order, 0.0) << "the 2D scene does not converge at t = " << times[k] << " s";
    EXPECT_LE(against_2d.rms, error_2d) << "t = " << times[k] << " s";
  }
}
