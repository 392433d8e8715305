// A 3D landslide (scenes/sliding_wedge_3d.json): Heinrich's wedge, a body from an STL file,
// sliding down a slope from an STL file across a flume with side walls. Its wave on the centre
// line must be the 2D scene's at the same spacing: the RMS difference of the free surface along
// the flume at t = 0.5 s no larger than the 2D scene's own discretisation error there
// (Richardson's estimate from its runs at dp, dp/2 and dp/4); t = 1 s is reported. No fluid particle may end
// inside the wedge or a wall. (Heinrich's crest and trough are the 2D test's, at the paper's dp.)
// The same wedge two-way coupled (scenes/sliding_wedge_coupled_3d.json), sliding on the slope
// through Bullet contact: its fall and the centre line at 0.5 s against the 2D coupled scene at
// the same spacing and numerics, each within the 2D scene's Richardson error.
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
std::vector<std::vector<double>> profiles(Simulation<Dim>& sim, Surface&& surface_at,
                                          const std::vector<double>& at = times) {
  std::vector<std::vector<double>> out;
  for (const double t : at) {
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

double surface_2d(const diagnostics::FluidSampler<2>& s, double x) { return s.surface_by_fluid_fraction(x); }
double surface_3d(const diagnostics::FluidSampler<3>& s, double x) {
  return s.surface_by_fluid_fraction(Vec<2>(x, centre_line));
}

std::vector<std::vector<double>> profiles_2d(double dp) {
  auto settings = validation::load<2>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_2d.json",
                                      {"/particle_spacing=" + std::to_string(dp)});
  Simulation<2> sim(settings);
  return profiles(sim, surface_2d);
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

// Richardson's estimate of a quantity's error at dp from its changes from dp to dp/2 (d1) and
// from dp/2 to dp/4 (d2), both taken as sizes: the observed order p = log2(d1 / d2), then
// e(dp) = d1 / (1 - 2^-p).
struct Richardson {
  double order, error;
};
Richardson richardson(double d1, double d2) {
  const double order = std::log2(d1 / d2);
  return {order, d1 / (1.0 - std::pow(2.0, -order))};
}

// The coupled wedge: how far its centroid has fallen (m) at each of fall_times, interpolated
// between the steps around each, and the surface along the centre line at the last of them.
const std::vector<double> fall_times{0.1, 0.2, 0.3, 0.4, 0.5};  // s
struct Slide {
  double start_x = 0.0;  // the centroid's x at t = 0, m
  std::vector<double> fall, profile;
};

template <int Dim, class Surface>
Slide slide(Simulation<Dim>& sim, Surface&& surface_at) {
  Slide out;
  const auto height = [&sim] { return sim.bodies()[0].state.centre.y(); };
  out.start_x = sim.bodies()[0].state.centre.x();
  const double start = height();
  double t_before = sim.time(), y_before = start;
  for (const double t : fall_times) {
    while (sim.time() < t - 1e-12) {
      t_before = sim.time(), y_before = height();
      sim.step();
    }
    const double w = (t - t_before) / (sim.time() - t_before);
    out.fall.push_back(start - (y_before + w * (height() - y_before)));
  }
  out.profile = profiles(sim, surface_at, {fall_times.back()}).front();
  return out;
}

// sliding_wedge_coupled_2d.json stepped as the 3D scene is (kick-drift-kick at CFL 0.8, delta-SPH),
// so that the two differ in the dimension only, with the wedge one spacing above the slope at
// every dp, as both scenes place it: the prescribed wedge's section (sliding_wedge_2d.json, lower
// left corner at x = 0.41 m) moved dp sqrt(2) along x, which is dp normal to the 45-degree slope.
Slide slide_2d(double dp) {
  const double left = 0.41 + dp * std::sqrt(2.0), right = left + 0.5;
  char wedge[160];
  std::snprintf(wedge, sizeof wedge, "/bodies/0/polygon=[[%.6f, 0.99], [%.6f, 0.49], [%.6f, 0.99]]", left, right,
                right);
  auto settings =
      validation::load<2>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_coupled_2d.json",
                          {"/particle_spacing=" + std::to_string(dp), "/time/integrator=\"kick_drift_kick\"",
                           "/time/cfl=0.8", "/density_filter={\"type\": \"none\", \"delta_sph\": 0.1}", wedge});
  Simulation<2> sim(settings);
  return slide(sim, surface_2d);
}

}  // namespace

TEST(SlidingWedge3d, CentreLineFollowsTheTwoDimensionalWave) {
  const auto settings = validation::load<3>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_3d.json");
  const double dp = settings.particle_spacing;
  Simulation<3> sim(settings);
  const auto three = profiles(sim, surface_3d);
  const auto coarse = profiles_2d(dp), fine = profiles_2d(0.5 * dp), finest = profiles_2d(0.25 * dp);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const Difference against_2d = difference(three[k], coarse[k]);
    // The 2D scene's error at dp (RMS over the profile), from its runs at dp, dp/2 and dp/4.
    const Difference step_coarse = difference(coarse[k], fine[k]), step_fine = difference(fine[k], finest[k]);
    const auto [order, error_2d] = richardson(step_coarse.rms, step_fine.rms);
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

TEST(SlidingWedge3d, CoupledWedgeSlidesAsInTwoDimensions) {
  const auto settings = validation::load<3>(IMPULSE_SOURCE_DIR "/scenes/sliding_wedge_coupled_3d.json");
  const double dp = settings.particle_spacing;
  Simulation<3> sim(settings);
  const Slide three = slide(sim, surface_3d);
  const Slide coarse = slide_2d(dp), fine = slide_2d(0.5 * dp), finest = slide_2d(0.25 * dp);
  ASSERT_NEAR(three.start_x, coarse.start_x, 1e-6) << "the 3D scene's wedge must start where the 2D one does at its dp";
  // The constraint keeps the wedge to the flume's section, not turning.
  const auto& wedge = sim.bodies()[0].state;
  EXPECT_NEAR(wedge.centre.z(), 0.5 * settings.domain.max.z(), 1e-12);
  EXPECT_LE(wedge.angular_velocity.norm(), 1e-12);
  for (std::size_t k = 0; k < fall_times.size(); ++k)
    std::printf(
        "t = %.1f s: the wedge has fallen %.4f m in 3D, %.4f m in 2D at dp = %.3f m, %.4f at dp/2, %.4f at dp/4\n",
        fall_times[k], three.fall[k], coarse.fall[k], dp, fine.fall[k], finest.fall[k]);
  const std::size_t last = fall_times.size() - 1;
  const auto fall_2d =
      richardson(std::abs(coarse.fall[last] - fine.fall[last]), std::abs(fine.fall[last] - finest.fall[last]));
  const double fall_difference = std::abs(three.fall[last] - coarse.fall[last]);
  const Difference against_2d = difference(three.profile, coarse.profile);
  const auto surface_2d_error =
      richardson(difference(coarse.profile, fine.profile).rms, difference(fine.profile, finest.profile).rms);
  std::printf(
      "t = %.1f s: fall 3D - 2D %.4f m, 2D error at dp %.4f m (observed order %.2f); centre line against 2D: RMS %.4f "
      "m, "
      "largest %.4f m (x = %.2f m), 2D error at dp %.4f m (RMS, observed order %.2f)\n",
      fall_times[last], fall_difference, fall_2d.error, fall_2d.order, against_2d.rms, against_2d.largest,
      against_2d.at, surface_2d_error.error, surface_2d_error.order);
  const auto e3 = extremes(three.profile), e2 = extremes(coarse.profile), e1 = extremes(fine.profile),
             e0 = extremes(finest.profile);
  std::printf("  highest surface (the crest): 3D %.4f m; 2D at dp %.4f, dp/2 %.4f, dp/4 %.4f m\n", e3.first, e2.first,
              e1.first, e0.first);
  EXPECT_GT(fall_2d.order, 0.0) << "the 2D wedge's fall does not converge";
  EXPECT_LE(fall_difference, fall_2d.error);
  EXPECT_GT(surface_2d_error.order, 0.0) << "the 2D coupled scene's surface does not converge";
  EXPECT_LE(against_2d.rms, surface_2d_error.error);
}
