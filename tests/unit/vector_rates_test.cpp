// The vector pair passes (fluid/vector_rates.hpp) against the scalar reference of rates.hpp, on
// jittered particles with random velocities, densities and pressures, fluid beside wall and body
// particles, a neighbour list whose skin lists pairs outside the support: every kernel, every
// viscosity model with every correction the vector passes cover, every density diffusion, open
// and periodic space, 2D and 3D, on every instruction set this CPU runs; the corrected Lo & Shao
// model's fused pass likewise. The two sum the same terms in another order,
// so they agree to round-off: relative 1e-12 of the field's largest value. The single-precision
// passes against the same reference, to the bound of a float sum (tolerance_single).
#include "impulse/fluid/vector_rates.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "impulse/fluid/eos_tait.hpp"
#include "impulse/fluid/lo_shao_corrected.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/vector_gradients.hpp"
#include "impulse/fluid/velocity_gradient.hpp"
#include "instruction_sets.hpp"

using namespace impulse;

namespace {

constexpr double tolerance = 1e-12;
// A particle's sum has n of about 40 terms in float (u = 2^-24 = 6e-8, inputs and each term
// rounded): |error| <= about n u sum|terms| = 2.4e-6 sum|terms| (Higham's bound for recursive
// summation), and on this block, whose free edges do not cancel, sum|terms| is within a few times
// the field's largest value.
constexpr double tolerance_single = 1e-5;

// A block of side^Dim lattice points at spacing dp jittered by 0.2 dp: the bottom layers wall,
// one corner body, the rest fluid with random state.
template <int Dim>
struct Block {
  ParticleSet<Dim> particles;
  NeighbourList<Dim> neighbours;
  boundaries::AnySpace<Dim> space;
  double h;

  Block(KernelType kernel_type, bool periodic, int side, std::uint32_t seed) {
    const double dp = 0.01;
    h = 1.3 * dp;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const int count = Dim == 2 ? side * side : side * side * side;
    for (int i = 0; i < count; ++i) {
      int rest = i;
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) {
        x[d] = ((rest % side) + 0.5 + 0.2 * unit(rng)) * dp;
        rest /= side;
      }
      Vec<Dim> v;
      for (int d = 0; d < Dim; ++d) v[d] = unit(rng);
      const int layer = static_cast<int>(x[Dim - 1] / dp);
      const Kind kind = layer < 2 ? Kind::wall : (x[0] < 3 * dp && layer < 5) ? Kind::body : Kind::fluid;
      const double density = 1000.0 * (1.0 + 0.01 * unit(rng));
      particles.add(x, kind == Kind::wall ? Vec<Dim>::Zero() : v, density, density * std::pow(dp, Dim), kind);
    }
    fluid::apply_equation_of_state(fluid::TaitEquationOfState{1000.0, 20.0, 7.0}, particles.density, particles.pressure,
                                   particles.sound_speed);
    const Vec<Dim> lower = Vec<Dim>::Zero(), upper = Vec<Dim>::Constant(side * dp);
    const double support =
        std::visit([](const auto& k) { return k.support_radius(); }, make_kernel<Dim>(kernel_type, h));
    const double skin = 0.8 * h;  // many listed pairs outside the support
    if (periodic) {
      boundaries::PeriodicSpace<Dim> p;
      p.lower = lower;
      p.length = upper - lower;
      p.axis[0] = true;
      space = p;
      neighbours = NeighbourList<Dim>(p, lower, upper, support, skin);
    } else {
      space = boundaries::OpenSpace<Dim>{};
      neighbours = NeighbourList<Dim>(lower, upper, support, skin);
    }
    particles.permute(neighbours.cell_order(particles.position));
    neighbours.build(particles.position);
  }
};

struct Fields {
  std::vector<double> density_rate, signal;
  std::vector<double> acceleration;  // components in a row
};

template <int Dim>
double relative_difference(const std::vector<double>& vector, const std::vector<double>& scalar) {
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    largest = std::max(largest, std::abs(scalar[i]));
    difference = std::max(difference, std::abs(vector[i] - scalar[i]));
  }
  return largest > 0.0 ? difference / largest : difference;
}

template <int Dim>
std::vector<double> components(const std::vector<Vec<Dim>>& v) {
  std::vector<double> out;
  for (const auto& x : v)
    for (int d = 0; d < Dim; ++d) out.push_back(x[d]);
  return out;
}

// Each relative difference within `bound`; the largest kept in `worst`.
void expect_within(std::initializer_list<double> differences, double bound, const std::string& what, double& worst) {
  for (const double e : differences) {
    EXPECT_LE(e, bound) << what;
    worst = std::max(worst, e);
  }
}

// The vector and the scalar pass fell back at the same particles' count, some but not half of n
// (so both branches of the inversion run).
void expect_fallbacks(std::int64_t vector, std::int64_t scalar, std::size_t n, const std::string& what) {
  EXPECT_EQ(vector, scalar) << what;
  EXPECT_GT(scalar, 0) << what;
  EXPECT_LT(scalar, static_cast<std::int64_t>(n) / 2) << what;
}

std::vector<fluid::AnyViscosity> models(double h) {
  const fluid::SpsConstants sps{0.12, 0.0066, 1.3 * h};
  return {fluid::ArtificialViscosity{0.1, h}, fluid::LaminarViscosity{1e-3},
          fluid::CentralViscosity{1e-3},      fluid::LaminarSpsViscosity{fluid::LaminarViscosity{1e-3}, sps},
          fluid::StressViscosity{1e-3, sps},  fluid::CentralSpsViscosity{fluid::CentralViscosity{1e-3}, sps}};
}

std::vector<fluid::AnyCorrection> corrections() {
  return {fluid::NoCorrection{}, fluid::CorrectViscous{}, fluid::CorrectAll{}};
}

// Random per-particle fields of the stress models and the correction: L_a near I on the fluid
// (I elsewhere, as the correction passes leave it), tau/rho, nu_t and k.
template <int Dim>
struct ExtraFields {
  std::vector<Mat<Dim>> correction, stress;
  std::vector<double> eddy_viscosity, isotropic;

  ExtraFields(const ParticleSet<Dim>& p, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Mat<Dim> l = Mat<Dim>::Identity(), t;
      for (int r = 0; r < Dim; ++r)
        for (int c = 0; c < Dim; ++c) {
          if (p.kind[i] == Kind::fluid) l(r, c) += 0.2 * unit(rng);
          t(r, c) = 0.05 * unit(rng);
        }
      correction.push_back(l);
      stress.push_back(0.5 * (t + t.transpose()));
      eddy_viscosity.push_back(1e-4 * (1.0 + unit(rng)));
      isotropic.push_back(1e-3 * (1.0 + unit(rng)));
    }
  }
};

std::vector<fluid::AnyDensityDiffusion> diffusions(double h) {
  const fluid::MolteniColagrossiDiffusion plain{0.1 * h * 20.0};
  return {fluid::NoDensityDiffusion{}, plain,
          fluid::FourtakasDiffusion{plain, 1000.0, 7.0 / (20.0 * 20.0), 1.0 / 7.0, {0.0, -9.81, 0.0}}};
}

template <int Dim>
void compare_all(int side) {
  const auto sets = impulse::testing::runnable_instruction_sets();
  if (sets.empty()) GTEST_SKIP() << "no SIMD instruction set on this CPU: the scalar passes run";
  double worst = 0.0, worst_single = 0.0;
  int cases = 0, cases_single = 0;
  for (std::int64_t target : sets) {
    hwy::SetSupportedTargetsForTest(target);
    ASSERT_EQ(fluid::vector::instruction_set(), hwy::TargetName(target));
    for (KernelType kernel_type : {KernelType::quadratic, KernelType::cubic_spline, KernelType::wendland_c2})
      for (bool periodic : {false, true}) {
        Block<Dim> block(kernel_type, periodic, side, 7u + static_cast<std::uint32_t>(kernel_type));
        const auto& p = block.particles;
        const AnyKernel<Dim> kernel = make_kernel<Dim>(kernel_type, block.h);
        const ExtraFields<Dim> extra(p, 11u);
        fluid::RatesInput<Dim> in{p.position,    p.velocity, p.density, p.pressure,
                                  p.sound_speed, p.mass,     p.kind,    p.velocity};
        in.correction = extra.correction;
        in.sps_stress = extra.stress;
        in.eddy_viscosity = extra.eddy_viscosity;
        in.sps_isotropic = extra.isotropic;
        const Vec<Dim> gravity = -9.81 * Vec<Dim>::Unit(Dim - 1);
        for (const auto& viscosity : models(block.h))
          for (const auto& correction : corrections())
            for (const auto& diffusion : diffusions(block.h)) {
              const bool compiled = std::visit(
                  [](const auto& model, const auto& corrected) {
                    return fluid::generic_pair_pass<std::decay_t<decltype(model)>, std::decay_t<decltype(corrected)>>();
                  },
                  viscosity, correction);
              ASSERT_EQ(fluid::vector::covers(viscosity, correction), compiled);
              if (!compiled) continue;
              const std::size_t n = p.size();
              std::vector<double> rate_s(n), rate_v(n), signal_s(n), signal_v(n), continuity_s(n), continuity_v(n);
              std::vector<Vec<Dim>> acceleration_s(n), acceleration_v(n);
              std::visit(
                  [&](const auto& k, const auto& model, const auto& corrected, const auto& space, const auto& diff) {
                    using Correction = std::decay_t<decltype(corrected)>;
                    if constexpr (fluid::generic_pair_pass<std::decay_t<decltype(model)>, Correction>())
                      fluid::continuity_and_momentum<Dim, Correction>(
                          k, model, space, block.neighbours, in, gravity,
                          fluid::RatesOutput<Dim>{rate_s, acceleration_s, signal_s}, diff);
                    fluid::continuity<Dim>(k, space, block.neighbours, in, continuity_s, diff);
                  },
                  kernel, viscosity, correction, block.space, diffusion);
              const fluid::vector::PairPassArguments<Dim> args{kernel,    viscosity,        correction, block.space,
                                                               diffusion, block.neighbours, in};
              fluid::vector::continuity_and_momentum(args, gravity,
                                                     fluid::RatesOutput<Dim>{rate_v, acceleration_v, signal_v});
              fluid::vector::continuity(args, continuity_v);
              const std::string what = std::string(hwy::TargetName(target)) + ", kernel " +
                                       std::to_string(static_cast<int>(kernel_type)) + (periodic ? ", periodic" : "") +
                                       ", viscosity " + std::to_string(viscosity.index()) + ", correction " +
                                       std::to_string(correction.index()) + ", diffusion " +
                                       std::to_string(diffusion.index());
              expect_within(
                  {relative_difference<Dim>(rate_v, rate_s), relative_difference<Dim>(signal_v, signal_s),
                   relative_difference<Dim>(continuity_v, continuity_s),
                   relative_difference<Dim>(components<Dim>(acceleration_v), components<Dim>(acceleration_s))},
                  tolerance, what, worst);
              ++cases;

              const auto single = fluid::vector::Precision::single_precision;
              const bool stress_family = std::holds_alternative<fluid::LaminarSpsViscosity>(viscosity) ||
                                         std::holds_alternative<fluid::StressViscosity>(viscosity) ||
                                         std::holds_alternative<fluid::CentralSpsViscosity>(viscosity);
              ASSERT_EQ(fluid::vector::covers(viscosity, correction, single), !stress_family);
              if (stress_family) continue;
              ASSERT_EQ(fluid::vector::lanes(single), 2 * fluid::vector::lanes());
              fluid::vector::PairPassArguments<Dim> single_args = args;
              single_args.precision = single;
              fluid::vector::continuity_and_momentum(single_args, gravity,
                                                     fluid::RatesOutput<Dim>{rate_v, acceleration_v, signal_v});
              fluid::vector::continuity(single_args, continuity_v);
              const std::initializer_list<double> single_differences = {
                  relative_difference<Dim>(rate_v, rate_s), relative_difference<Dim>(signal_v, signal_s),
                  relative_difference<Dim>(continuity_v, continuity_s),
                  relative_difference<Dim>(components<Dim>(acceleration_v), components<Dim>(acceleration_s))};
              expect_within(single_differences, tolerance_single, what + ", single precision", worst_single);
              for (const double e : single_differences)
                EXPECT_GT(e, 0.0) << what << ", single precision";  // it did round: the float pass ran
              ++cases_single;
            }
      }
  }
  hwy::SetSupportedTargetsForTest(0);
  std::printf("%dD: %d cases on %zu instruction set(s), largest relative difference %.2e\n", Dim, cases, sets.size(),
              worst);
  std::printf("%dD, single precision: %d cases, largest relative difference %.2e\n", Dim, cases_single, worst_single);
}

TEST(VectorRates, AgreeWithTheScalarPasses2D) { compare_all<2>(24); }

TEST(VectorRates, AgreeWithTheScalarPasses3D) { compare_all<3>(12); }

template <int Dim>
std::vector<double> entries(const std::vector<Mat<Dim>>& matrices) {
  std::vector<double> out;
  for (const auto& m : matrices) out.insert(out.end(), m.data(), m.data() + Dim * Dim);
  return out;
}

// The velocity gradient (uncorrected, and corrected with L_a in the same sweep) and the Bonet-Lok
// matrices alone (fluid/vector_gradients.hpp) against the scalar passes, on every kernel, open and
// periodic space, every instruction set; the same fallbacks.
template <int Dim>
void compare_gradient_sums(int side) {
  const auto sets = impulse::testing::runnable_instruction_sets();
  if (sets.empty()) GTEST_SKIP() << "no SIMD instruction set on this CPU: the scalar passes run";
  // High enough that some particles (the most disordered) fall back and most do not.
  const double min_reciprocal_condition = 0.8;
  double worst = 0.0;
  int cases = 0;
  for (std::int64_t target : sets) {
    hwy::SetSupportedTargetsForTest(target);
    for (KernelType kernel_type : {KernelType::quadratic, KernelType::cubic_spline, KernelType::wendland_c2})
      for (bool periodic : {false, true}) {
        Block<Dim> block(kernel_type, periodic, side, 5u + static_cast<std::uint32_t>(kernel_type));
        const auto& p = block.particles;
        const AnyKernel<Dim> kernel = make_kernel<Dim>(kernel_type, block.h);
        const std::size_t n = p.size();
        std::vector<Mat<Dim>> gradient_s(n), gradient_v(n), corrected_s(n), corrected_v(n), correction_s(n),
            correction_v(n), matrices_s(n), matrices_v(n);
        std::int64_t fallbacks_s = 0, matrix_fallbacks_s = 0;
        std::visit(
            [&](const auto& k, const auto& space) {
              fluid::velocity_gradient<Dim>(k, space, block.neighbours, p.position, p.velocity, p.mass, p.density,
                                            p.kind, {}, gradient_s);
              fallbacks_s = fluid::corrected_velocity_gradient<Dim>(k, space, block.neighbours, p.position, p.velocity,
                                                                    p.mass, p.density, p.kind, min_reciprocal_condition,
                                                                    correction_s, corrected_s);
              matrix_fallbacks_s =
                  fluid::bonet_lok_matrices<Dim>(k, space, block.neighbours, p.position, p.mass, p.density, p.kind,
                                                 min_reciprocal_condition, matrices_s);
            },
            kernel, block.space);
        const fluid::vector::GradientArguments<Dim> args{kernel,     block.space, block.neighbours, p.position,
                                                         p.velocity, p.mass,      p.density,        p.kind};
        fluid::vector::velocity_gradient(args, gradient_v);
        const std::int64_t fallbacks_v =
            fluid::vector::corrected_velocity_gradient(args, min_reciprocal_condition, correction_v, corrected_v);
        const std::int64_t matrix_fallbacks_v =
            fluid::vector::bonet_lok_matrices(args, min_reciprocal_condition, matrices_v);
        const std::string what = std::string(hwy::TargetName(target)) + ", kernel " +
                                 std::to_string(static_cast<int>(kernel_type)) + (periodic ? ", periodic" : "");
        expect_fallbacks(fallbacks_v, fallbacks_s, n, what);
        EXPECT_EQ(matrix_fallbacks_v, matrix_fallbacks_s) << what;
        expect_within({relative_difference<Dim>(entries<Dim>(gradient_v), entries<Dim>(gradient_s)),
                       relative_difference<Dim>(entries<Dim>(corrected_v), entries<Dim>(corrected_s)),
                       relative_difference<Dim>(entries<Dim>(correction_v), entries<Dim>(correction_s)),
                       relative_difference<Dim>(entries<Dim>(matrices_v), entries<Dim>(matrices_s))},
                      tolerance, what, worst);
        ++cases;
      }
  }
  hwy::SetSupportedTargetsForTest(0);
  std::printf("%dD gradient sums: %d cases on %zu instruction set(s), largest relative difference %.2e\n", Dim, cases,
              sets.size(), worst);
}

TEST(VectorGradients, AgreeWithTheScalarPasses2D) { compare_gradient_sums<2>(24); }

TEST(VectorGradients, AgreeWithTheScalarPasses3D) { compare_gradient_sums<3>(12); }

// The corrected Lo & Shao model's fused pass (L_a in the same sweep) against the scalar pass of
// lo_shao_corrected.hpp: every kernel, both corrections, every density diffusion, open and
// periodic space, a viscous velocity apart from the velocity (as the extrapolated walls give),
// every instruction set; the same fallbacks.
template <int Dim>
void compare_fused_lo_shao(int side) {
  const auto sets = impulse::testing::runnable_instruction_sets();
  if (sets.empty()) GTEST_SKIP() << "no SIMD instruction set on this CPU: the scalar passes run";
  const double min_reciprocal_condition = 0.8;  // as compare_gradient_sums: both branches run
  double worst = 0.0;
  int cases = 0;
  for (std::int64_t target : sets) {
    hwy::SetSupportedTargetsForTest(target);
    for (KernelType kernel_type : {KernelType::quadratic, KernelType::cubic_spline, KernelType::wendland_c2})
      for (bool periodic : {false, true}) {
        Block<Dim> block(kernel_type, periodic, side, 3u + static_cast<std::uint32_t>(kernel_type));
        const auto& p = block.particles;
        const AnyKernel<Dim> kernel = make_kernel<Dim>(kernel_type, block.h);
        const std::size_t n = p.size();
        std::vector<Vec<Dim>> viscous_velocity = p.velocity;
        for (std::size_t i = 0; i < n; ++i)
          if (p.kind[i] != Kind::fluid) viscous_velocity[i] = -0.5 * p.velocity[i] + Vec<Dim>::Constant(0.1);
        for (const bool apart : {false, true}) {
          const fluid::RatesInput<Dim> in{p.position,    p.velocity, p.density, p.pressure,
                                          p.sound_speed, p.mass,     p.kind,    apart ? viscous_velocity : p.velocity};
          const Vec<Dim> gravity = -9.81 * Vec<Dim>::Unit(Dim - 1);
          const fluid::AnyViscosity viscosity = fluid::LaminarViscosity{1e-3};
          for (const fluid::AnyCorrection& correction :
               {fluid::AnyCorrection{fluid::CorrectViscous{}}, fluid::AnyCorrection{fluid::CorrectAll{}}})
            for (const auto& diffusion : diffusions(block.h)) {
              std::vector<double> rate_s(n), rate_v(n), signal_s(n), signal_v(n);
              std::vector<Vec<Dim>> acceleration_s(n), acceleration_v(n);
              std::vector<Mat<Dim>> correction_s(n), correction_v(n);
              const std::int64_t fallbacks_s = std::visit(
                  [&](const auto& k, const auto& corrected, const auto& space, const auto& diff) -> std::int64_t {
                    using Correction = std::decay_t<decltype(corrected)>;
                    if constexpr (Correction::viscous)
                      return fluid::lo_shao_corrected_rates<Dim, Correction>(
                          k, std::get<fluid::LaminarViscosity>(viscosity), space, block.neighbours, in, gravity,
                          min_reciprocal_condition, correction_s,
                          fluid::RatesOutput<Dim>{rate_s, acceleration_s, signal_s}, diff);
                    return -1;
                  },
                  kernel, correction, block.space, diffusion);
              const fluid::vector::PairPassArguments<Dim> args{kernel,    viscosity,        correction, block.space,
                                                               diffusion, block.neighbours, in};
              const std::int64_t fallbacks_v =
                  fluid::vector::lo_shao_corrected_rates(args, gravity, min_reciprocal_condition, correction_v,
                                                         fluid::RatesOutput<Dim>{rate_v, acceleration_v, signal_v});
              const std::string what =
                  std::string(hwy::TargetName(target)) + ", kernel " + std::to_string(static_cast<int>(kernel_type)) +
                  (periodic ? ", periodic" : "") + (apart ? ", viscous velocity apart" : "") + ", correction " +
                  std::to_string(correction.index()) + ", diffusion " + std::to_string(diffusion.index());
              expect_fallbacks(fallbacks_v, fallbacks_s, n, what);
              expect_within({relative_difference<Dim>(rate_v, rate_s), relative_difference<Dim>(signal_v, signal_s),
                             relative_difference<Dim>(components<Dim>(acceleration_v), components<Dim>(acceleration_s)),
                             relative_difference<Dim>(entries<Dim>(correction_v), entries<Dim>(correction_s))},
                            tolerance, what, worst);
              ++cases;
            }
        }
      }
  }
  hwy::SetSupportedTargetsForTest(0);
  std::printf("%dD fused Lo & Shao: %d cases on %zu instruction set(s), largest relative difference %.2e\n", Dim, cases,
              sets.size(), worst);
}

TEST(VectorLoShaoCorrected, AgreesWithTheScalarPass2D) { compare_fused_lo_shao<2>(24); }

TEST(VectorLoShaoCorrected, AgreesWithTheScalarPass3D) { compare_fused_lo_shao<3>(12); }

// The signal and the rates are not all zero: the comparison above compares something.
TEST(VectorRates, TheBlockHasPairsInsideAndOutsideTheSupport) {
  Block<2> block(KernelType::wendland_c2, false, 24, 7u);
  const auto& p = block.particles;
  std::size_t inside = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::uint32_t b : block.neighbours.of(a)) inside += (p.position[a] - p.position[b]).norm() < 2.0 * block.h;
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, block.neighbours.entries());
}

}  // namespace
