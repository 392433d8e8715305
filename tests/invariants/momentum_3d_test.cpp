// The stepping core in 3D: two colliding blocks of fluid without gravity or walls. The pair
// forces are antisymmetric and central, so total linear momentum is conserved to round-off by
// every integrator, and angular momentum by the predictor-corrector and the kick-drift-kick
// scheme (the argument of invariants/momentum_test.cpp holds axis by axis in 3D).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "impulse/errors.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

Settings<3> colliding_blocks_3d(KernelType kernel, IntegratorType integrator) {
  Settings<3> s;
  s.file = "colliding_blocks_3d";
  s.name = "colliding_blocks_3d";
  s.domain = {Vec<3>(-1, -1, -1), Vec<3>(1, 1, 1)};
  s.particle_spacing = 0.025;
  s.kernel = kernel;
  s.sound_speed = 20.0;
  s.viscosity = fluid::ViscosityModel::artificial;
  s.artificial_alpha = 0.1;
  s.integrator = integrator;
  s.end_time = 1.0;
  s.output.interval = 1.0;
  return s;
}

// Two blocks on the lattice, moving at each other, at rest density: mass rho0 dp^3 each.
setup::InitialState<3> blocks(const Settings<3>& s) {
  setup::InitialState<3> out;
  const double dp = s.particle_spacing;
  auto block = [&](const Vec<3>& min, const Vec<3>& max, const Vec<3>& velocity) {
    for (double x = min.x() + dp / 2; x < max.x(); x += dp)
      for (double y = min.y() + dp / 2; y < max.y(); y += dp)
        for (double z = min.z() + dp / 2; z < max.z(); z += dp)
          out.particles.add(Vec<3>(x, y, z), velocity, s.reference_density, s.reference_density * dp * dp * dp,
                            Kind::fluid);
  };
  block(Vec<3>(-0.25, -0.1, -0.1), Vec<3>(0.0, 0.1, 0.1), Vec<3>(1.5, 0.3, -0.2));
  block(Vec<3>(0.0, -0.05, -0.075), Vec<3>(0.2, 0.15, 0.1), Vec<3>(-1.0, -0.2, 0.4));
  return out;
}

struct Totals {
  Vec<3> momentum = Vec<3>::Zero();
  Vec<3> angular_momentum = Vec<3>::Zero();  // about the origin
  double kinetic_energy = 0.0;
  double scale = 0.0;  // sum of |m v|: what round-off is relative to
};

Totals totals(const ParticleSet<3>& p) {
  Totals t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<3> mv = p.mass[i] * p.velocity[i];
    t.momentum += mv;
    t.angular_momentum += p.position[i].cross(mv);
    t.kinetic_energy += 0.5 * mv.dot(p.velocity[i]);
    t.scale += mv.norm();
  }
  return t;
}

}  // namespace

class Momentum3d : public ::testing::TestWithParam<std::tuple<KernelType, IntegratorType>> {};

TEST_P(Momentum3d, IsConservedToRoundOff) {
  const auto& [kernel, integrator] = GetParam();
  const Settings<3> settings = colliding_blocks_3d(kernel, integrator);
  Simulation<3> sim(settings, blocks(settings));
  const Totals before = totals(sim.particles());
  for (int n = 0; n < 60; ++n) sim.step();
  const Totals after = totals(sim.particles());
  EXPECT_LT(after.kinetic_energy, 0.99 * before.kinetic_energy) << "the blocks did not interact";
  EXPECT_LT((after.momentum - before.momentum).norm(), 1e-13 * before.scale)
      << "before " << before.momentum.transpose() << ", after " << after.momentum.transpose();
  if (integrator != IntegratorType::verlet) {
    EXPECT_LT((after.angular_momentum - before.angular_momentum).norm(), 1e-13 * before.scale)
        << "before " << before.angular_momentum.transpose() << ", after " << after.angular_momentum.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(
    KernelsAndIntegrators, Momentum3d,
    ::testing::Combine(::testing::Values(KernelType::quadratic, KernelType::cubic_spline, KernelType::wendland_c2),
                       ::testing::Values(IntegratorType::predictor_corrector, IntegratorType::verlet,
                                         IntegratorType::kick_drift_kick)));

// The central laminar form (note 12 of docs/paper-notes.md), laminar and laminar + SPS, through
// the same code in 3D: every viscous pair force is central, so both momenta stay to round-off.
TEST(Momentum3dCentralViscosity, IsConservedToRoundOff) {
  for (const auto model : {fluid::ViscosityModel::laminar, fluid::ViscosityModel::laminar_sps}) {
    Settings<3> settings = colliding_blocks_3d(KernelType::wendland_c2, IntegratorType::predictor_corrector);
    settings.viscosity = model;
    settings.laminar_form = fluid::LaminarForm::central;
    settings.kinematic_viscosity = 0.01;
    settings.sps.filter_width = settings.particle_spacing;
    Simulation<3> sim(settings, blocks(settings));
    const Totals before = totals(sim.particles());
    for (int n = 0; n < 60; ++n) sim.step();
    const Totals after = totals(sim.particles());
    EXPECT_LT(after.kinetic_energy, 0.99 * before.kinetic_energy) << "the blocks did not interact";
    EXPECT_LT((after.momentum - before.momentum).norm(), 1e-13 * before.scale);
    EXPECT_LT((after.angular_momentum - before.angular_momentum).norm(), 1e-13 * before.scale)
        << "before " << before.angular_momentum.transpose() << ", after " << after.angular_momentum.transpose();
  }
}
