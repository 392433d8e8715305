// Tait equation of state (paper eq. 9) and its inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "impulse/fluid/eos_tait.hpp"

using impulse::fluid::TaitEquationOfState;

TEST(TaitEquationOfState, PressureFollowsEquationNine) {
  const TaitEquationOfState eos{1000.0, 20.0, 7.0};
  EXPECT_DOUBLE_EQ(eos.stiffness(), 20.0 * 20.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_NEAR(eos.pressure(1010.0), eos.stiffness() * (std::pow(1.01, 7) - 1.0), 1e-9);
  EXPECT_LT(eos.pressure(990.0), 0.0);
}

TEST(TaitEquationOfState, InverseAndSoundSpeed) {
  const TaitEquationOfState eos{998.0, 15.0, 7.0};
  for (double p : {0.0, 100.0, 5000.0, 2.0e4}) EXPECT_NEAR(eos.pressure(eos.density_at(p)), p, 1e-8 * (1 + p));
  // c^2 = dP/drho
  const double rho = 1003.0, d = 1e-4;
  const double slope = (eos.pressure(rho + d) - eos.pressure(rho - d)) / (2 * d);
  EXPECT_NEAR(eos.local_sound_speed(rho), std::sqrt(slope), 1e-6);
}

// Both branches of the pass: gamma = 7 by multiplications, any other gamma by pow.
TEST(TaitEquationOfState, PassMatchesPointwiseFormulas) {
  for (const double gamma : {7.0, 1.0, 7.15}) {
    const TaitEquationOfState eos{1000.0, 30.0, gamma};
    std::vector<double> rho{990.0, 1000.0, 1004.5, 1020.0}, p(4), c(4);
    impulse::fluid::apply_equation_of_state(eos, rho, p, c);
    for (std::size_t i = 0; i < rho.size(); ++i) {
      EXPECT_NEAR(p[i], eos.pressure(rho[i]), 1e-12 * eos.stiffness()) << "gamma " << gamma;
      EXPECT_NEAR(c[i], eos.local_sound_speed(rho[i]), 1e-13 * 30.0) << "gamma " << gamma;
    }
  }
}
