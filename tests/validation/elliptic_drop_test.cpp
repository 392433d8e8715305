// Elliptic drop (Monaghan 1994; paper Sec. 4.2, Table 1) against the exact solution.
// The semi-major axis is measured from the second moment of the fluid about the centre of
// mass: the exact flow is linear, so every particle's y scales by b(t) and
// b(t) = sqrt(sum m y^2 (t) / sum m y^2 (0)) (b(0) = 1 m). The largest |y| of the particles,
// scaled the same way, is reported beside it.
// Asserted: within 0.5 % at 1, 2, 3, 4 ms (the paper: 0.55 % at 4 ms) for artificial viscosity,
// laminar (Lo & Shao and central forms), and laminar + Bonet-Lok correction; the run stays
// stable to 8 ms (the paper's went
// unstable after 4 ms) with the error there reported and below 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "reference_csv.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

struct Moments {
  double second = 0.0;   // sum m (y - y_c)^2
  double largest = 0.0;  // max |y - y_c|
};

Moments measure(const ParticleSet<2>& p) {
  double mass = 0.0, y_centre = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    y_centre += p.mass[i] * p.position[i].y();
  }
  y_centre /= mass;
  Moments m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dy = p.position[i].y() - y_centre;
    m.second += p.mass[i] * dy * dy;
    m.largest = std::max(m.largest, std::abs(dy));
  }
  return m;
}

// A shipped scene, with the overrides of the variant.
struct Variant {
  std::string scene;
  std::vector<std::string> overrides;
  std::string label() const { return scene + (overrides.empty() ? "" : " " + overrides.front()); }
};

void PrintTo(const Variant& v, std::ostream* out) { *out << v.label(); }

}  // namespace

class EllipticDrop : public ::testing::TestWithParam<Variant> {};

TEST_P(EllipticDrop, SemiMajorAxisFollowsTheExactSolution) {
  auto exact =
      reference::read_reference_csv(IMPULSE_SOURCE_DIR "/tests/data/monaghan1994_elliptical_drop_analytical.csv");
  Simulation<2> sim(validation::load(IMPULSE_SOURCE_DIR "/scenes/" + GetParam().scene + ".json", GetParam().overrides));
  const Moments start = measure(sim.particles());
  std::vector<double> t{0.0}, b{1.0}, b_max{1.0};
  while (sim.time() < 0.008) {
    sim.step();
    const Moments now = measure(sim.particles());
    t.push_back(sim.time());
    b.push_back(std::sqrt(now.second / start.second));
    b_max.push_back(now.largest / start.largest);
  }
  auto at = [&](const std::vector<double>& series, double time) {
    std::size_t k = 1;
    while (k + 1 < t.size() && t[k] < time) ++k;
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return series[k - 1] + w * (series[k] - series[k - 1]);
  };
  std::printf("%s: %zu particles, %lld steps to %.4f s, %lld Bonet-Lok fallbacks at the end\n",
              GetParam().label().c_str(), sim.particles().size(), static_cast<long long>(sim.step_count()), sim.time(),
              static_cast<long long>(sim.correction_fallbacks()));
  for (std::size_t k = 0; k < exact["t_s"].size(); ++k) {
    const double time = std::stod(exact["t_s"][k]);
    if (time == 0.0) continue;
    const double reference = std::stod(exact["semi_major_b_m"][k]);
    const double error = at(b, time) / reference - 1.0;
    std::printf("  t = %.4f s  b exact %.5f  b (second moment) %.5f (%+.3f %%)  b (max |y|) %.5f (%+.3f %%)\n", time,
                reference, at(b, time), 100 * error, at(b_max, time), 100 * (at(b_max, time) / reference - 1.0));
    const bool asserted = std::abs(time - 0.001) < 1e-9 || std::abs(time - 0.002) < 1e-9 ||
                          std::abs(time - 0.003) < 1e-9 || std::abs(time - 0.004) < 1e-9;
    if (asserted) {
      EXPECT_LE(std::abs(error), 0.005) << "t = " << time;
    }
    if (std::abs(time - 0.008) < 1e-9) {
      EXPECT_LE(std::abs(error), 0.02) << "t = " << time;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, EllipticDrop,
                         ::testing::Values(Variant{"elliptic_drop_artificial_2d", {}},
                                           Variant{"elliptic_drop_laminar_2d", {}}, Variant{"elliptic_drop_2d", {}},
                                           Variant{"elliptic_drop_laminar_2d", {"/viscosity/laminar_form=central"}},
                                           Variant{"elliptic_drop_laminar_2d",
                                                   {"/viscosity/laminar_form=central",
                                                    "/viscosity/isotropic_weights=true"}}));
