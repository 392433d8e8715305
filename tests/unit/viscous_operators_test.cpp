// The viscous building blocks on a perturbed lattice patch with free edges:
// - Bonet-Lok: the corrected velocity gradient of any linear field is exact to round-off at
//   every particle where L is used (interior and surface); the uncorrected one is not at the surface;
// - the SPS stress of a rigid rotation is zero with the correction;
// - the Lo & Shao laminar term approximates nu * Laplacian(v) in the interior;
// - the central form approximates nu (Laplacian(v) + 2 grad div v) in the interior, and its pair
//   forces (with or without SPS) keep linear and angular momentum to round-off.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/central_viscosity.hpp"
#include "impulse/fluid/isotropic_weights.hpp"
#include "impulse/fluid/lo_shao_corrected.hpp"
#include "impulse/fluid/particle_shifting.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/sps_turbulence.hpp"
#include "impulse/fluid/velocity_gradient.hpp"

using namespace impulse;

namespace {

const boundaries::OpenSpace<2> open_space;

struct Patch {
  double dp = 0.01;  // before the kernel, whose h is set from it
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  kernels::CubicSpline<2> kernel;

  // n x n particles at spacing dp, each displaced by up to `jitter` dp; h = `h_over_dp` dp.
  Patch(int n, double jitter, double h_over_dp = 1.3) : kernel{h_over_dp * dp} {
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
  const auto fallbacks = fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass,
                                                      p.density, p.kind, 0.1, L);
  EXPECT_LT(fallbacks, 5);  // only the corners may be ill-conditioned
  const Mat<2> rotation = (Mat<2>() << 0.0, -3.0, 3.0, 0.0).finished();
  const Mat<2> shear = (Mat<2>() << 0.0, 2.0, 0.0, 0.0).finished();
  const Mat<2> stretch = (Mat<2>() << -100.0, 0.0, 0.0, 100.0).finished();
  for (const Mat<2>& field : {rotation, shear, stretch}) {
    patch.set_velocity(field, Vec<2>(0.3, -0.1));
    fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density,
                                p.kind, L, G);
    fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density,
                                p.kind, {}, G_raw);
    double worst_corrected = 0.0, worst_raw_surface = 0.0;
    std::size_t corrected = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (L[i] == Mat<2>::Identity()) continue;  // fell back
      ++corrected;
      worst_corrected = std::max(worst_corrected, (G[i] - field).norm() / field.norm());
      if (patch.depth(i, n) < 1.0)
        worst_raw_surface = std::max(worst_raw_surface, (G_raw[i] - field).norm() / field.norm());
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
  fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density, p.kind, 0.1,
                               L);
  fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density,
                              p.kind, L, G);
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
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::LaminarViscosity{nu}, open_space,
                                                         patch.neighbours, in, Vec<2>::Zero(),
                                                         fluid::RatesOutput<2>{drho, acceleration, signal});
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (patch.depth(i, n) > 3.0) worst = std::max(worst, (acceleration[i] - Vec<2>(2 * nu, 2 * nu)).norm() / (2 * nu));
  std::printf("laminar term vs nu Laplacian(v) on the lattice interior: worst relative error %.3e\n", worst);
  EXPECT_LT(worst, 0.02);
}

namespace {

// Quadratic velocity fields and nu (Laplacian(v) + 2 grad div v) / nu, exact for them: a shear
// along the lattice axes, the same shear turned by 45 degrees (both divergence-free), and one
// with a divergence.
struct QuadraticField {
  const char* name;
  Vec<2> (*velocity)(const Vec<2>&);
  Vec<2> exact;
};
const QuadraticField quadratic_fields[] = {
    {"u = y^2", [](const Vec<2>& x) { return Vec<2>(x.y() * x.y(), 0.0); }, Vec<2>(2, 0)},
    {"u = x^2, v = -2 x y", [](const Vec<2>& x) { return Vec<2>(x.x() * x.x(), -2 * x.x() * x.y()); }, Vec<2>(2, 0)},
    {"u = y^2, v = x^2 - x y",  // Laplacian (2, 2), grad div = (-1, 0)
     [](const Vec<2>& x) { return Vec<2>(x.y() * x.y(), x.x() * x.x() - x.x() * x.y()); }, Vec<2>(0, 2)},
};

}  // namespace

// The central term's kernel sums are fourth moments of r_ab, which a square lattice makes
// anisotropic when few neighbours are in reach: the error is large at h = 1.3 dp and falls as
// h/dp grows (figures in docs/validation.md and note 12 of docs/paper-notes.md). Three
// quadratic fields, with nu (Laplacian(v) + 2 grad div v) exact: a shear along the lattice axes,
// the same shear turned by 45 degrees (both divergence-free), and one with a divergence.
TEST(CentralViscosity, ApproximatesTheLaplacianAndTheBulkTermAsTheKernelWidens) {
  const double nu = 1e-3;
  for (const QuadraticField& field : quadratic_fields) {
    std::vector<double> errors;
    for (const double h_over_dp : {1.3, 2.0, 2.5, 3.0}) {
      const int n = 40;
      Patch patch(n, 0.0, h_over_dp);
      auto& p = patch.particles;
      for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = field.velocity(p.position[i]);
      std::vector<double> drho(p.size()), signal(p.size());
      std::vector<Vec<2>> acceleration(p.size());
      fluid::RatesInput<2> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
      fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::CentralViscosity{nu}, open_space,
                                                             patch.neighbours, in, Vec<2>::Zero(),
                                                             fluid::RatesOutput<2>{drho, acceleration, signal});
      const Vec<2> exact = nu * field.exact;
      double worst = 0.0;
      const double reach = patch.kernel.support_radius() / patch.dp;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (patch.depth(i, n) > reach + 0.5) worst = std::max(worst, (acceleration[i] - exact).norm() / exact.norm());
      std::printf("central term, %s, lattice interior, h = %.1f dp: worst relative error %.3e\n", field.name, h_over_dp,
                  worst);
      errors.push_back(worst);
    }
    EXPECT_GT(errors[0], 0.1) << field.name;  // the anisotropy at h = 1.3 dp: a change here is news
    for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << field.name;
  }
}

// With the isotropic pair weights (isotropic_weights.hpp) the central term is nu (Laplacian(v) +
// 2 grad div v) to round-off on the lattice's interior at any h, for the same three fields. Near
// the patch's cut edge and on jittered particles the figures of both are printed.
TEST(CentralViscosity, IsotropicWeightsMakeTheLatticeExact) {
  const double nu = 1e-3;
  for (const double jitter : {0.0, 0.1}) {
    for (const double h_over_dp : {1.3, 2.0}) {
      const int n = 40;
      Patch patch(n, jitter, h_over_dp);
      auto& p = patch.particles;
      std::vector<fluid::Quartic<2>> weights(p.size());
      fluid::isotropic_weights<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density, {},
                                  weights);
      for (const QuadraticField& field : quadratic_fields) {
        for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = field.velocity(p.position[i]);
        std::vector<double> drho(p.size()), signal(p.size());
        std::vector<Vec<2>> plain(p.size()), weighted(p.size());
        fluid::RatesInput<2> in{p.position,    p.velocity, p.density, p.pressure,
                                p.sound_speed, p.mass,     p.kind,    p.velocity};
        fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::CentralViscosity{nu}, open_space,
                                                               patch.neighbours, in, Vec<2>::Zero(),
                                                               fluid::RatesOutput<2>{drho, plain, signal});
        in.isotropic_weights = weights;
        fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::CentralViscosity{nu}, open_space,
                                                               patch.neighbours, in, Vec<2>::Zero(),
                                                               fluid::RatesOutput<2>{drho, weighted, signal});
        const Vec<2> exact = nu * field.exact;
        const double reach = patch.kernel.support_radius() / patch.dp;
        double interior_plain = 0, interior = 0, edge_plain = 0, edge = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const double e_plain = (plain[i] - exact).norm() / exact.norm(),
                       e = (weighted[i] - exact).norm() / exact.norm();
          const double depth = patch.depth(i, n);
          if (depth > 2 * reach + 0.5) {
            interior_plain = std::max(interior_plain, e_plain);
            interior = std::max(interior, e);
          } else if (depth > 1.0) {
            edge_plain = std::max(edge_plain, e_plain);
            edge = std::max(edge, e);
          }
        }
        std::printf("jitter %.1f, h = %.1f dp, %s: interior %.3e (unweighted %.3e), near the edge %.3e (%.3e)\n",
                    jitter, h_over_dp, field.name, interior, interior_plain, edge, edge_plain);
        // On disordered particles the error is the disorder's, for either; printed, not held.
        if (jitter == 0.0) {
          EXPECT_LT(interior, 1e-10) << field.name << ", h = " << h_over_dp << " dp";
        }
      }
    }
  }
}

// The same in 3D: 15 monomials, a cubic lattice at h = 1.3 dp, a divergence-free shear and a
// field with a divergence.
TEST(CentralViscosity, IsotropicWeightsMakeTheLatticeExactIn3D) {
  const double nu = 1e-3, dp = 0.01;
  const int n = 16;
  const kernels::CubicSpline<3> kernel{1.3 * dp};
  const boundaries::OpenSpace<3> space;
  ParticleSet<3> p;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add(Vec<3>((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp), Vec<3>::Zero(), 1000.0, 1000.0 * dp * dp * dp,
              Kind::fluid);
  NeighbourList<3> neighbours(Vec<3>::Zero(), Vec<3>::Constant(n * dp), kernel.support_radius(), 0.0);
  p.permute(neighbours.cell_order(p.position));
  neighbours.build(p.position);
  std::vector<fluid::Quartic<3>> weights(p.size());
  fluid::isotropic_weights<3>(kernel, space, neighbours, p.position, p.mass, p.density, {}, weights);
  struct Field {
    const char* name;
    Vec<3> (*velocity)(const Vec<3>&);
    Vec<3> exact;  // nu (Laplacian v + 2 grad div v) / nu
  };
  const Field fields[] = {
      {"u = y^2", [](const Vec<3>& x) { return Vec<3>(x.y() * x.y(), 0.0, 0.0); }, Vec<3>(2, 0, 0)},
      // div v = 2 z - x: Laplacian (0, 0, 4), 2 grad div = (-2, 0, 4)
      {"w = x^2 + z^2 - x z",
       [](const Vec<3>& x) { return Vec<3>(0.0, 0.0, x.x() * x.x() + x.z() * x.z() - x.x() * x.z()); },
       Vec<3>(-2, 0, 8)},
  };
  for (const Field& field : fields) {
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = field.velocity(p.position[i]);
    std::vector<double> drho(p.size()), signal(p.size());
    std::vector<Vec<3>> plain(p.size()), weighted(p.size());
    fluid::RatesInput<3> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
    fluid::continuity_and_momentum<3, fluid::NoCorrection>(kernel, fluid::CentralViscosity{nu}, space, neighbours, in,
                                                           Vec<3>::Zero(), fluid::RatesOutput<3>{drho, plain, signal});
    in.isotropic_weights = weights;
    fluid::continuity_and_momentum<3, fluid::NoCorrection>(kernel, fluid::CentralViscosity{nu}, space, neighbours, in,
                                                           Vec<3>::Zero(),
                                                           fluid::RatesOutput<3>{drho, weighted, signal});
    const Vec<3> exact = nu * field.exact;
    double interior_plain = 0, interior = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec<3>& x = p.position[i];
      const double depth = std::min({x.x(), x.y(), x.z(), n * dp - x.x(), n * dp - x.y(), n * dp - x.z()}) / dp;
      if (depth < 2 * 2.6 + 0.5) continue;
      interior_plain = std::max(interior_plain, (plain[i] - exact).norm() / exact.norm());
      interior = std::max(interior, (weighted[i] - exact).norm() / exact.norm());
    }
    std::printf("3D lattice, h = 1.3 dp, %s: interior %.3e (unweighted %.3e)\n", field.name, interior, interior_plain);
    EXPECT_LT(interior, 1e-10) << field.name;
    EXPECT_GT(interior_plain, 1e-3) << field.name;  // the anisotropy is there to remove
  }
}

// Sum_a m_a a_a and sum_a m_a r_a x a_a over a jittered patch with random velocities, against the
// sum of their magnitudes: zero to round-off when every pair force is central and antisymmetric.
template <class Viscosity>
void expect_momentum_kept(const Viscosity& viscosity, bool with_eddy_viscosity) {
  Patch patch(20, 0.3);
  auto& p = patch.particles;
  const std::size_t n = p.size();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> nu_t(n), k(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] = Vec<2>(u(rng), u(rng));
    p.density[i] = 1000.0 + 5.0 * u(rng);
    nu_t[i] = 1e-3 * (1.0 + u(rng));
    k[i] = 1e-2 * (1.0 + u(rng));
  }
  std::vector<double> drho(n), signal(n);
  std::vector<Vec<2>> acceleration(n);
  fluid::RatesInput<2> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
  if (with_eddy_viscosity) in.eddy_viscosity = nu_t, in.sps_isotropic = k;
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, viscosity, open_space, patch.neighbours, in,
                                                         Vec<2>::Zero(),
                                                         fluid::RatesOutput<2>{drho, acceleration, signal});
  Vec<2> linear = Vec<2>::Zero();
  double angular = 0.0, linear_scale = 0.0, angular_scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2> force = p.mass[i] * acceleration[i];
    const double torque = p.position[i].x() * force.y() - p.position[i].y() * force.x();
    linear += force, angular += torque;
    linear_scale += force.norm(), angular_scale += std::abs(torque);
  }
  EXPECT_LT(linear.norm(), 1e-13 * linear_scale);
  EXPECT_LT(std::abs(angular), 1e-13 * angular_scale);
}

TEST(CentralViscosity, PairForcesKeepLinearAndAngularMomentum) {
  expect_momentum_kept(fluid::CentralViscosity{1e-2}, false);
}
TEST(CentralViscosity, WithSpsPairForcesKeepLinearAndAngularMomentum) {
  expect_momentum_kept(fluid::CentralSpsViscosity{{1e-2}, {}}, true);
}

TEST(CentralViscosity, ARigidRotationFeelsNoForce) {
  Patch patch(20, 0.3);
  auto& p = patch.particles;
  patch.set_velocity((Mat<2>() << 0.0, -5.0, 5.0, 0.0).finished(), Vec<2>(0.2, -0.4));
  std::vector<double> drho(p.size()), signal(p.size());
  std::vector<Vec<2>> acceleration(p.size());
  fluid::RatesInput<2> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::CentralViscosity{1e-2}, open_space,
                                                         patch.neighbours, in, Vec<2>::Zero(),
                                                         fluid::RatesOutput<2>{drho, acceleration, signal});
  // Scale: nu |v| / dp^2 = 1e-2 * 0.5 / 1e-4 = 50 m/s^2 for a velocity that is not rigid.
  double worst = 0.0;
  for (const Vec<2>& a : acceleration) worst = std::max(worst, a.norm());
  EXPECT_LT(worst, 1e-11);
}

TEST(BonetLok, ClosedFormConditionMatchesSvd) {
  const Mat<2> M = (Mat<2>() << 0.9, 0.2, -0.1, 0.45).finished();
  const auto sigma = Eigen::JacobiSVD<Mat<2>>(M).singularValues();
  EXPECT_NEAR(fluid::reciprocal_condition<2>(M), sigma[1] / sigma[0], 1e-14);
  EXPECT_EQ(fluid::reciprocal_condition<2>(Mat<2>::Zero()), 0.0);
  EXPECT_NEAR(fluid::reciprocal_condition<2>(Mat<2>::Identity()), 1.0, 1e-15);
}

// L_a falls back to the identity exactly where the reciprocal condition is below the threshold
// (or M is singular or not finite), and is M's inverse elsewhere.
TEST(BonetLok, FallbackCriterionAgreesWithTheReciprocalCondition) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  int inverted = 0, fell_back = 0;
  for (int k = 0; k < 20000; ++k) {
    Mat<2> M;
    M << entry(rng), entry(rng), entry(rng), entry(rng);
    if (k % 2 == 0) M(1, 0) = M(0, 1);  // symmetric, as M_a is for a radial kernel
    for (const double t : {0.0, 0.05, 0.1, 0.5}) {
      const double rcond = fluid::reciprocal_condition<2>(M);
      if (std::abs(rcond - t) < 1e-9) continue;  // on the threshold round-off may decide
      Mat<2> L;
      const bool ok = fluid::invert_or_fall_back<2>(M, t, L);
      ASSERT_EQ(ok, rcond >= t && rcond > 0.0) << "rcond " << rcond << ", t " << t;
      if (ok) {
        EXPECT_LT((L * M - Mat<2>::Identity()).norm(), 1e-9 / rcond);
        ++inverted;
      } else {
        EXPECT_EQ(L, Mat<2>::Identity());
        ++fell_back;
      }
    }
  }
  EXPECT_GT(inverted, 1000);
  EXPECT_GT(fell_back, 1000);
  Mat<2> L;
  EXPECT_FALSE(fluid::invert_or_fall_back<2>(Mat<2>::Zero(), 0.0, L));  // singular: never inverted
  Mat<2> infinite = Mat<2>::Identity();
  infinite(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fluid::invert_or_fall_back<2>(infinite, 0.1, L));
}

TEST(BonetLok, FusedPassEqualsTheTwoPasses) {
  Patch patch(16, 0.25);
  auto& p = patch.particles;
  patch.set_velocity((Mat<2>() << 1.0, -2.0, 0.5, 3.0).finished(), Vec<2>(0.1, 0.2));
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] += Vec<2>(std::sin(40 * p.position[i].y()), 0.0);
  std::vector<Mat<2>> L1(p.size()), G1(p.size()), L2(p.size()), G2(p.size());
  const auto f1 = fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass,
                                               p.density, p.kind, 0.1, L1);
  fluid::velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position, p.velocity, p.mass, p.density,
                              p.kind, L1, G1);
  const auto f2 = fluid::corrected_velocity_gradient<2>(patch.kernel, open_space, patch.neighbours, p.position,
                                                        p.velocity, p.mass, p.density, p.kind, 0.1, L2, G2);
  EXPECT_EQ(f1, f2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT((L1[i] - L2[i]).norm(), 1e-12 * L1[i].norm());
    EXPECT_LT((G1[i] - G2[i]).norm(), 1e-10 * (1.0 + G1[i].norm()));
  }
}

// The paper's corrected model in one sweep equals a Bonet-Lok pass followed by the generic
// corrected pair pass.
template <class Correction>
void expect_fused_lo_shao_equals_two_passes() {
  Patch patch(18, 0.2);
  auto& p = patch.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& x = p.position[i];
    p.velocity[i] = Vec<2>(std::sin(30 * x.y()), x.x() * x.x());
    p.density[i] = 1000.0 + 5.0 * std::cos(20 * x.x());
    p.pressure[i] = 100.0 * (p.density[i] - 1000.0);
    p.sound_speed[i] = 20.0;
  }
  const std::size_t n = p.size();
  std::vector<Mat<2>> L1(n), L2(n);
  std::vector<double> d1(n), d2(n), s1(n), s2(n);
  std::vector<Vec<2>> a1(n), a2(n);
  const fluid::LaminarViscosity viscosity{1e-2};
  fluid::bonet_lok_matrices<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density, p.kind, 0.1,
                               L1);
  fluid::RatesInput<2> in{p.position, p.velocity, p.density, p.pressure, p.sound_speed, p.mass, p.kind, p.velocity};
  in.correction = L1;
  fluid::continuity_and_momentum<2, Correction>(patch.kernel, viscosity, open_space, patch.neighbours, in,
                                                Vec<2>(0, -9.81), fluid::RatesOutput<2>{d1, a1, s1});
  in.correction = {};
  fluid::lo_shao_corrected_rates<2, Correction>(patch.kernel, viscosity, open_space, patch.neighbours, in,
                                                Vec<2>(0, -9.81), 0.1, L2, fluid::RatesOutput<2>{d2, a2, s2});
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(d1[i], d2[i], 1e-9 * (1 + std::abs(d1[i])));
    EXPECT_LT((a1[i] - a2[i]).norm(), 1e-9 * (1 + a1[i].norm()));
    EXPECT_LT((L1[i] - L2[i]).norm(), 1e-12);
  }
}

TEST(LoShaoCorrected, FusedPassEqualsTwoPassesViscousOnly) {
  expect_fused_lo_shao_equals_two_passes<fluid::CorrectViscous>();
}
TEST(LoShaoCorrected, FusedPassEqualsTwoPassesAllGradients) {
  expect_fused_lo_shao_equals_two_passes<fluid::CorrectAll>();
}

TEST(DensityDiffusion, SmoothsABumpAndConservesTheVolumeWeightedSum) {
  Patch patch(24, 0.1);
  auto& p = patch.particles;
  const Vec<2> centre(0.12, 0.12);
  std::size_t peak = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.density[i] = 1000.0 + 10.0 * std::exp(-(p.position[i] - centre).squaredNorm() / (0.03 * 0.03));
    p.pressure[i] = 0.0;
    p.sound_speed[i] = 20.0;
    if (p.density[i] > p.density[peak]) peak = i;
  }
  const std::size_t n = p.size();
  std::vector<double> rate(n), signal(n);
  std::vector<Vec<2>> acceleration(n);
  const fluid::RatesInput<2> in{p.position,    p.velocity, p.density, p.pressure,
                                p.sound_speed, p.mass,     p.kind,    p.velocity};
  const double h = patch.kernel.h;
  const fluid::MolteniColagrossiDiffusion diffusion{0.1 * h * 20.0};
  fluid::continuity_and_momentum<2, fluid::NoCorrection>(patch.kernel, fluid::ArtificialViscosity{0.0, h}, open_space,
                                                         patch.neighbours, in, Vec<2>::Zero(),
                                                         fluid::RatesOutput<2>{rate, acceleration, signal}, diffusion);
  double weighted_sum = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    weighted_sum += p.mass[i] / p.density[i] * rate[i];
    scale += p.mass[i] / p.density[i] * std::abs(rate[i]);
  }
  EXPECT_LT(rate[peak], 0.0);                        // the bump flattens
  EXPECT_LT(std::abs(weighted_sum), 1e-12 * scale);  // what leaves one particle enters another
}

TEST(ParticleShifting, LeavesARegularLatticeAloneAndRegularisesAJitteredOne) {
  const int n = 24;
  Patch regular(n, 0.0), jittered(n, 0.2);
  auto shifts = [&](Patch& patch) {
    auto& p = patch.particles;
    std::vector<Vec<2>> shift(p.size());
    fluid::particle_shifts<2>(patch.kernel, open_space, patch.neighbours, p.position, p.mass, p.density, p.kind,
                              0.5 * patch.kernel.h * patch.kernel.h, shift);
    return shift;
  };
  const auto none = shifts(regular);
  double largest = 0.0;
  for (std::size_t i = 0; i < none.size(); ++i)
    if (regular.depth(i, n) > 3.0) largest = std::max(largest, none[i].norm());
  EXPECT_LT(largest, 1e-12);
  // Shifting a jittered lattice brings the particles closer to a uniform concentration:
  // the spread of the kernel sum over the interior shrinks.
  auto spread = [&](Patch& patch) {
    auto& p = patch.particles;
    double sum = 0.0, sum2 = 0.0;
    int count = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      if (patch.depth(a, n) < 4.0) continue;
      double c = p.mass[a] / p.density[a] * patch.kernel.value(0.0);
      for (auto b : patch.neighbours.of(a)) {
        const double r = (p.position[a] - p.position[b]).norm();
        if (r < patch.kernel.support_radius()) c += p.mass[b] / p.density[b] * patch.kernel.value(r);
      }
      sum += c, sum2 += c * c, ++count;
    }
    return std::sqrt(sum2 / count - (sum / count) * (sum / count));
  };
  const double before = spread(jittered);
  const auto shift = shifts(jittered);
  for (std::size_t i = 0; i < shift.size(); ++i) jittered.particles.position[i] += shift[i];
  const double after = spread(jittered);
  std::printf("kernel-sum spread of a jittered lattice: %.4e before one shift, %.4e after\n", before, after);
  EXPECT_LT(after, 0.8 * before);
}
