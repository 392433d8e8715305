// Water entry of a 30-degree wedge. At constant speed (scenes/wedge_slamming_2d.json) against
// the similarity solution (tests/data/slamming_wedge_similarity.md), at two spacings. With
// two-way coupling, the free-fall drop of a 30-degree wedge
// (scenes/wedge_drop_2d.json) against the drop test of Zhao, Faltinsen & Aarsnes (1996)
// (tests/data/wedge_drop_zhao1996.md). The experiment's force on its 0.2 m measuring section,
// per metre, and Zhao et al.'s own fully nonlinear 2D computation of it bound the 2D run's
// force from below and above: over the record the computation lies 23 % above the measurement
// (its peak 29 %), and the measuring section carries 12 % more than the rig's mean load per
// metre, so a 2D model is expected between the two. Each bound widens by the digitised
// series' stated reading uncertainty (250 N on the section, 0.05 m/s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "impulse/bodies/body_state.hpp"
#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/simulation.hpp"
#include "reference_csv.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

double trapezoid(const std::vector<double>& t, const std::vector<double>& y, double until) {
  double sum = 0.0;
  for (std::size_t k = 1; k < t.size() && t[k] <= until + 1e-12; ++k)
    sum += 0.5 * (y[k] + y[k - 1]) * (t[k] - t[k - 1]);
  return sum;
}

// The highest value of y's centred moving average over `window` (s) and its time, until `until`.
std::pair<double, double> smoothed_peak(const std::vector<double>& t, const std::vector<double>& y, double window,
                                        double until) {
  std::pair<double, double> peak{-1e300, 0.0};
  for (std::size_t k = 0; k < t.size() && t[k] <= until; ++k) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (std::abs(t[j] - t[k]) <= 0.5 * window) sum += y[j], ++n;
    if (sum / n > peak.first) peak = {sum / n, t[k]};
  }
  return peak;
}

// What the constant-speed wedge run gives against the similarity solution: the slope C of the
// line F / (rho V^2) = C V (t - t0) through the per-step force over 0.02-0.06 s, and the sensors'
// C_p profile in the similarity coordinate xi = (distance from the apex along the face) / (V t),
// each row interpolated to a grid of xi and averaged over the rows of 0.03-0.05 s.
struct WedgeAtConstantSpeed {
  double particle_spacing = 0.0, force_slope = 0.0, peak_cp = 0.0, peak_at = 0.0;
  std::vector<double> xi, profile;
};

WedgeAtConstantSpeed run_wedge_at_constant_speed(double particle_spacing) {
  const double speed = 1.0, rho0 = 1000.0, deadrise = 30.0 * M_PI / 180.0, row_interval = 0.0005;
  const auto settings = validation::load(IMPULSE_SOURCE_DIR "/scenes/wedge_slamming_2d.json",
                                         {"/particle_spacing=" + std::to_string(particle_spacing)});
  const auto& sensors = settings.output.body_loads.at("wedge").sensors;
  const double apex_y = sensors[0].y() - sensors[0].x() * std::tan(deadrise);
  std::vector<double> distance;
  for (const auto& s : sensors) distance.push_back(std::hypot(s.x(), s.y() - apex_y));

  WedgeAtConstantSpeed run;
  run.particle_spacing = particle_spacing;
  for (double x = 0.0; x <= 4.0 + 1e-9; x += 0.05) run.xi.push_back(x);
  run.profile.assign(run.xi.size(), 0.0);
  int rows = 0;
  std::vector<double> t, force;
  Simulation<2> sim(settings);
  double next_row = 0.03;
  while (sim.time() < settings.end_time) {
    sim.step();
    if (sim.time() >= 0.02)
      t.push_back(sim.time()), force.push_back(sim.bodies()[0].fluid_force.y() / (rho0 * speed * speed));
    if (sim.time() < next_row || next_row > 0.05 + 1e-9) continue;
    next_row += row_interval;
    const diagnostics::FluidSampler<2> sampler(sim.particles(), sim.settings().smoothing_kernel());
    std::vector<double> similarity(sensors.size()), cp(sensors.size());
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      const auto at = bodies::point_position(sim.bodies()[0].state, sensors[k]);
      cp[k] =
          sampler.interpolate(at, sim.particles().pressure, diagnostics::wet_fraction) / (0.5 * rho0 * speed * speed);
      similarity[k] = distance[k] / (speed * sim.time());
    }
    for (std::size_t j = 0; j < run.xi.size(); ++j)
      run.profile[j] += run.xi[j] > similarity.back() ? 0.0 : reference::interpolate(similarity, cp, run.xi[j]);
    ++rows;
  }
  for (auto& v : run.profile) v /= rows;
  const auto peak = std::max_element(run.profile.begin(), run.profile.end());
  run.peak_cp = *peak;
  run.peak_at = run.xi[static_cast<std::size_t>(peak - run.profile.begin())];
  // Least-squares slope of force against t.
  double mt = 0.0, mf = 0.0, stt = 0.0, stf = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) mt += t[k] / t.size(), mf += force[k] / t.size();
  for (std::size_t k = 0; k < t.size(); ++k) stt += (t[k] - mt) * (t[k] - mt), stf += (t[k] - mt) * (force[k] - mf);
  run.force_slope = stf / stt / speed;
  std::printf(
      "wedge at 1 m/s, dp = %.4f m (%zu particles, %d sensor rows): F / (rho V^2) = C V (t - t0) with C = %.2f, "
      "t0 = %.2f ms; peak C_p %.2f at %.2f V t along the face\n",
      particle_spacing, sim.particles().size(), rows, run.force_slope, 1e3 * (mt - mf / (stf / stt)), run.peak_cp,
      run.peak_at);
  return run;
}

}  // namespace

// The similarity solution's vertical force is 13.83 rho V^3 t (a fit to it with 1.9 % error);
// Wagner's flat-plate theory, 23.25 rho V^3 t at this deadrise, is known to over-predict it.
// The run's force must lie between the two and come closer to the similarity solution as dp
// halves, and so must the RMS difference of the C_p profile from the similarity solution's
// (tests/data/slamming_wedge_similarity_cp.csv) over the wetted length, from the apex to the
// spray root at 3.06 V t along the face. At the finer spacing the pressure peak must sit at the similarity solution's
// place, 2.849 V t from the apex, within one sensor spacing (5 mm, 0.167 V t at the window's start) and the profile
// grid's 0.05. At the coarser one the kernel's reach (2h = 14 mm, 0.28-0.47 V t in the window) is wider than that
// bound, and the peak is only printed.
TEST(WedgeSlamming, ForceAndPressureConvergeTowardTheSimilaritySolution) {
  const double similarity_force = 13.83, fit_error = 0.019, wagner = std::pow(M_PI, 3) / (4.0 / 3.0);
  const double peak_at = (1.0 + 0.4243) / 0.5, place_bound = 0.005 / 0.03 + 0.05;
  const auto similarity =
      reference::read_reference_csv(IMPULSE_SOURCE_DIR "/tests/data/slamming_wedge_similarity_cp.csv");
  const auto s_ref = reference::column(similarity, "s_over_Vt"), cp_ref = reference::column(similarity, "cp");
  const double spray_root = 3.06;
  const auto profile_rms = [&](const WedgeAtConstantSpeed& run) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < s_ref.size() && s_ref[k] <= spray_root; ++k, ++n)
      sum += std::pow(reference::interpolate(run.xi, run.profile, s_ref[k]) - cp_ref[k], 2);
    return std::sqrt(sum / n);
  };
  const auto coarse = run_wedge_at_constant_speed(0.005), fine = run_wedge_at_constant_speed(0.0025);
  std::printf("RMS C_p - similarity solution over the wetted length: %.3f at dp = 0.005 m, %.3f at 0.0025 m\n",
              profile_rms(coarse), profile_rms(fine));
  for (const auto& run : {coarse, fine}) {
    EXPECT_GT(run.force_slope, similarity_force * (1.0 - fit_error)) << "dp " << run.particle_spacing;
    EXPECT_LT(run.force_slope, wagner) << "dp " << run.particle_spacing;
  }
  EXPECT_LT(std::abs(fine.force_slope - similarity_force), std::abs(coarse.force_slope - similarity_force));
  EXPECT_LT(profile_rms(fine), profile_rms(coarse));
  EXPECT_NEAR(fine.peak_at, peak_at, place_bound);
}

TEST(WedgeDrop, ForceAndSpeedLieBetweenTheDropTestAndItsTwoDimensionalTheory) {
  const std::string data = IMPULSE_SOURCE_DIR "/tests/data/";
  const auto force_csv = reference::read_reference_csv(data + "wedge_drop_zhao1996_force.csv");
  const auto speed_csv = reference::read_reference_csv(data + "wedge_drop_zhao1996_velocity.csv");
  const auto t_ref = reference::column(force_csv, "t_s"), measured = reference::column(force_csv, "measured_N"),
             theory = reference::column(force_csv, "nonlinear_2d_N");
  const auto t_speed_ref = reference::column(speed_csv, "t_s"),
             speed_ref = reference::column(speed_csv, "velocity_down_m_per_s");
  const double section = 0.2, reading_force = 250.0 / section, reading_speed = 0.05;  // N/m, m/s
  const double mass = 241.0, g = 9.81, v0 = 6.15, end = 0.025;
  std::vector<double> per_metre(measured.size()), theory_per_metre(theory.size());
  for (std::size_t k = 0; k < measured.size(); ++k)
    per_metre[k] = measured[k] / section, theory_per_metre[k] = theory[k] / section;

  const auto settings = validation::load(IMPULSE_SOURCE_DIR "/scenes/wedge_drop_2d.json");
  Simulation<2> sim(settings);
  std::vector<double> t{0.0}, force{0.0}, speed{v0};
  while (sim.time() < end) {
    sim.step();
    t.push_back(sim.time());
    force.push_back(sim.bodies()[0].fluid_force.y());
    speed.push_back(-sim.bodies()[0].state.velocity.y());
  }
  const double v_end = reference::interpolate(t, speed, end);

  // Impulse over the record: measured section, per metre, and the 2D theory.
  const double impulse = trapezoid(t, force, end), impulse_measured = trapezoid(t_ref, per_metre, end),
               impulse_theory = trapezoid(t_ref, theory_per_metre, end), impulse_reading = reading_force * end;
  // The body's own momentum balance, m (v0 - v) = impulse - m g t. The trapezoid over the
  // step-end forces and the integrator's own rule differ by about one step's change of force
  // over the record, some 1/400 of the impulse here; the bound is 1 %.
  const double momentum = mass * (v0 - v_end), expected_momentum = impulse - mass * g * end;
  const auto [peak, peak_time] = smoothed_peak(t, force, 0.001, end);
  const auto measured_peak = std::max_element(per_metre.begin(), per_metre.end());
  const auto theory_peak = std::max_element(theory_per_metre.begin(), theory_per_metre.end());
  const double measured_peak_time = t_ref[static_cast<std::size_t>(measured_peak - per_metre.begin())],
               theory_peak_time = t_ref[static_cast<std::size_t>(theory_peak - theory_per_metre.begin())];
  // The speed a body of this mass would have under each reference force over the record.
  const double v_theory = v0 + g * end - impulse_theory / mass,
               v_rig = reference::interpolate(t_speed_ref, speed_ref, end);

  std::printf(
      "wedge drop, dp = %.4f m (%zu particles, %zu steps): impulse over 0-%.3f s %.1f N s/m (measuring section %.1f, "
      "2D theory %.1f, reading +-%.1f); momentum balance m (v0 - v) = %.1f against impulse - m g t = %.1f N s/m\n",
      settings.particle_spacing, sim.particles().size(), t.size() - 1, end, impulse, impulse_measured, impulse_theory,
      impulse_reading, momentum, expected_momentum);
  std::printf(
      "  force peak (1 ms moving average) %.2f kN/m at %.2f ms (measured %.2f at %.1f ms, 2D theory %.2f at %.1f ms); "
      "speed at %.0f ms %.3f m/s (rig %.2f, under the 2D theory's force %.3f)\n",
      peak / 1e3, 1e3 * peak_time, *measured_peak / 1e3, 1e3 * measured_peak_time, *theory_peak / 1e3,
      1e3 * theory_peak_time, 1e3 * end, v_end, v_rig, v_theory);
  for (std::size_t k = 0; k < t_ref.size(); ++k)
    std::printf("  t = %5.1f ms: force %6.2f kN/m (measured %6.2f, 2D theory %6.2f), speed %.3f m/s (rig %.2f)\n",
                1e3 * t_ref[k], reference::interpolate(t, force, t_ref[k]) / 1e3, per_metre[k] / 1e3,
                theory_per_metre[k] / 1e3, reference::interpolate(t, speed, t_ref[k]),
                reference::interpolate(t_speed_ref, speed_ref, t_ref[k]));

  EXPECT_GT(impulse, impulse_measured - impulse_reading);
  EXPECT_LT(impulse, impulse_theory + impulse_reading);
  EXPECT_GT(peak, *measured_peak - reading_force);
  EXPECT_LT(peak, *theory_peak + reading_force);
  // The peak comes as the flow reaches the knuckles: between the measured and the computed
  // peak's times, give or take the digitised series' spacing there (1 ms).
  EXPECT_GT(peak_time, measured_peak_time - 0.001);
  EXPECT_LT(peak_time, theory_peak_time + 0.001);
  EXPECT_LT(v_end, v_rig + reading_speed);
  EXPECT_GT(v_end, v_theory - impulse_reading / mass);
  EXPECT_NEAR(momentum, expected_momentum, 0.01 * expected_momentum);
  EXPECT_EQ(sim.fluid_inside_bodies(), 0u);
}
