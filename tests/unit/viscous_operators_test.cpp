// The viscous building blocks on a perturbed lattice patch with free edges:
// - Bonet-Lok: the corrected velocity gradient of any linear field is exact to round-off at
//   every particle where L is used (interior and surface); the uncorrected one is not at the surface;
// - the SPS stress of a rigid rotation is zero with the correction;
// - the Lo & Shao laminar term approximates nu * Laplacian(v) in the interior.
#include <gtest/gtest.h>

#include <random>

#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/sps_turbulence.hpp"
#include "impulse/fluid/velocity_gradient.hpp"

using namespace impulse;

namespace {

const boundaries::OpenSpace<2> open_space;

struct Patch {
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  kernels::CubicSpline<2> kernel{0.013};
  double dp = 0.01;

  // n x n particles at spacing dp, each displaced by up to `jitter` dp.
  Patch(int n, double jitter) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-jitter * dp, jitter * dp);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        particles.add(Vec<2>((i + 0.5) * dp + u(rng), (j + 0.5) * dp + u(rng)), Vec<2>::Zero(), 1000.0,
                      1000.0 * dp * dp, Kind::fluid);
    neighbours = NeighbourList<2>(Vec<2>(0, 0), Vec<2>(n * dp, n * dp), kernel.support_radius(), 0.0);
    particles.permute(neighbours.cell_order(particles.position));
    neighbours.build(particles.position);
  }

  void set_velocity(const Mat<2>& G, const Vec<2>& v0) {
    for (std::size_t i = 0; i < particles.size(); ++i) particles.velocity[i] = G * particles.position[i] + v0;
  }

  // Distance from the particle to the patch's edge, in dp.
  double depth(std::size_t i, int n) const {
    const Vec<2>& x = particles.position[i];
    return std::min({x.x(), x.y(), n * dp - x.x(), n * dp - x.y()}) / dp;
  }
};

}  // namespace

TEST(BonetLok, CorrectedGradientOfLinearFieldsIsExact) {
  const int n = 24;
  Patch patch(n, 0.2);
  auto& p = patch.particles;
  std::vector<Mat<2>> L(p.size()), G(p.size()), G_raw(p.size());
  const auto fallbacks = fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density,
                                                      p.kind, 0.1, L);
  EXPECT_LT(fallbacks, 5);  // only the corners may be ill-conditioned
  const Mat<2> rotation = (Mat<2>() << 0.0, -3.0, 3.0, 0.0).finished();
  const Mat<2> shear = (Mat<2>() << 0.0, 2.0, 0.0, 0.0).finished();
  const Mat<2> stretch = (Mat<2>() << -100.0, 0.0, 0.0, 100.0).finished();
  for (const Mat<2>& field : {rotation, shear, stretch}) {
    patch.set_velocity(field, Vec<2>(0.3, -0.1));
    fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density, p.kind, L, G);
    fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density, p.kind, {},
                                G_raw);
    double worst_corrected = 0.0, worst_raw_surface = 0.0;
    std::size_t corrected = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (L[i] == Mat<2>::Identity()) continue;  // fell back
      ++corrected;
      worst_corrected = std::max(worst_corrected, (G[i] - field).norm() / field.norm());
      if (patch.depth(i, n) < 1.0) worst_raw_surface = std::max(worst_raw_surface, (G_raw[i] - field).norm() / field.norm());
    }
    EXPECT_GE(corrected, p.size() - 4);
    EXPECT_LT(worst_corrected, 1e-12);
    EXPECT_GT(worst_raw_surface, 0.1);  // the uncorrected gradient is far off at the surface
  }
}

TEST(BonetLok, ViscousStressOfARigidRotationIsZero) {
  Patch patch(20, 0.2);
  auto& p = patch.particles;
  patch.set_velocity((Mat<2>() << 0.0, -5.0, 5.0, 0.0).finished(), Vec<2>::Zero());
  std::vector<Mat<2>> L(p.size()), G(p.size()), tau(p.size());
  fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density, p.kind, 0.1, L);
  fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density, p.kind, L, G);
  fluid::viscous_stress<2>(1e-3, fluid::SpsConstants{0.12, 0.0066, patch.dp}, p.kind, G, tau);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (L[i] != Mat<2>::Identity()) worst = std::max(worst, tau[i].norm());
  // Scale: the stress a strain rate of 5 1/s would give, (C_s dp)^2 |S| S ~ 3.6e-5 m^2/s^2.
  EXPECT_LT(worst, 1e-15);
}

TEST(LaminarViscosity, ApproximatesTheLaplacianInTheInterior) {
  const int n = 30;
  Patch patch(n, 0.0);
  auto& p = patch.particles;
  const double nu = 1e-3;
  for (std::size_t i = 0; i < p.size(); ++i) {  // u = y^2, v = x^2 - x y: Laplacian (2, 2)
    const Vec<2>& x = p.position[i];
    p.velocity[i] = Vec<2>(x.y() * x.y(), x.x() * x.x() - x.x() * x.y());
  }
  std::vector<double> drho(p.size()), signal(p.size());
  std::vector<Vec<2>> acceleration(p.size());
  fluid::RatesInput<2> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::LaminarViscosity{nu, patch.kernel.h}, open_space,
                                                          patch.neighbours, in, Vec<2>::Zero(),
                                                          fluid::RatesOutput<2>{drho, acceleration, signal});
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (patch.depth(i, n) > 3.0) worst = std::max(worst, (acceleration[i] - Vec<2>(2 * nu, 2 * nu)).norm() / (2 * nu));
  std::printf("laminar term vs nu Laplacian(v) on the lattice interior: worst relative error %.3e\n", worst);
  EXPECT_LT(worst, 0.02);
}

TEST(BonetLok, ClosedFormConditionMatchesSvd) {
  const Mat<2> M = (Mat<2>() << 0.9, 0.2, -0.1, 0.45).finished();
  const auto sigma = Eigen::JacobiSVD<Mat<2>>(M).singularValues();
  EXPECT_NEAR(fluid::reciprocal_condition<2>(M), sigma[1] / sigma[0], 1e-14);
  EXPECT_EQ(fluid::reciprocal_condition<2>(Mat<2>::Zero()), 0.0);
  EXPECT_NEAR(fluid::reciprocal_condition<2>(Mat<2>::Identity()), 1.0, 1e-15);
}
