// Kernels: normalisation, compact support, gradient antisymmetry, dW/dr against finite
// differences, for the quadratic (ERRATA item 1), cubic spline and Wendland C2 kernels.
#include <gtest/gtest.h>

#include <cmath>

#include "impulse/kernels.hpp"

using namespace impulse;

template <class K>
class KernelTest : public ::testing::Test {};

template <int D, template <int> class K>
struct Case {
  static constexpr int Dim = D;
  using Kernel = K<D>;
};
using Cases = ::testing::Types<Case<2, kernels::Quadratic>, Case<2, kernels::CubicSpline>, Case<2, kernels::WendlandC2>,
                               Case<3, kernels::Quadratic>, Case<3, kernels::CubicSpline>, Case<3, kernels::WendlandC2>>;
TYPED_TEST_SUITE(KernelTest, Cases);

// Sum of W dV on a fine lattice approximates the integral of W over its support: must be 1.
TYPED_TEST(KernelTest, IntegratesToOne) {
  constexpr int Dim = TypeParam::Dim;
  const double h = 0.1;
  typename TypeParam::Kernel kernel(h);
  const double spacing = h / (Dim == 2 ? 80.0 : 30.0);
  const int n = static_cast<int>(std::ceil(kernel.support_radius() / spacing)) + 1;
  double sum = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if constexpr (Dim == 2) {
        sum += kernel.value(spacing * std::hypot(i, j)) * spacing * spacing;
      } else {
        for (int k = -n; k <= n; ++k)
          sum += kernel.value(spacing * std::sqrt(double(i * i + j * j + k * k))) * spacing * spacing * spacing;
      }
    }
  EXPECT_NEAR(sum, 1.0, 2e-4);
}

TYPED_TEST(KernelTest, VanishesOutsideItsSupport) {
  typename TypeParam::Kernel kernel(0.2);
  const double R = kernel.support_radius();
  EXPECT_DOUBLE_EQ(R, 0.4);
  EXPECT_EQ(kernel.value(R), 0.0);
  EXPECT_EQ(kernel.value(1.5 * R), 0.0);
  EXPECT_EQ(kernel.derivative(R * 1.01), 0.0);
  EXPECT_NEAR(kernel.value(R * (1 - 1e-9)), 0.0, 1e-6 * kernel.value(0.0));
  EXPECT_GT(kernel.value(0.0), 0.0);
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifference) {
  typename TypeParam::Kernel kernel(0.05);
  const double eps = 1e-7;
  for (double q = 0.05; q < 1.99; q += 0.0731) {
    const double r = q * kernel.h;
    const double fd = (kernel.value(r + eps) - kernel.value(r - eps)) / (2 * eps);
    EXPECT_NEAR(kernel.derivative(r), fd, 1e-6 * std::abs(kernel.value(0.0) / kernel.h)) << "q = " << q;
  }
}

// The closed form the gradient uses against the derivative it stands for, across the support
// (including the cubic spline's two branches) and outside it.
TYPED_TEST(KernelTest, DerivativeOverRadiusMatchesDerivativeDividedByRadius) {
  typename TypeParam::Kernel kernel(0.05);
  for (double q = 0.013; q < 2.2; q += 0.0417) {
    const double r = q * kernel.h;
    EXPECT_NEAR(kernel.derivative_over_r(r), kernel.derivative(r) / r,
                1e-12 * std::abs(kernel.value(0.0)) / (kernel.h * kernel.h)) << "q = " << q;
  }
}

TYPED_TEST(KernelTest, GradientIsAntisymmetricAndRadial) {
  constexpr int Dim = TypeParam::Dim;
  typename TypeParam::Kernel kernel(0.1);
  Vec<Dim> xa = Vec<Dim>::Constant(0.3), xb = xa;
  xb[0] += 0.07;
  xb[1] -= 0.04;
  const Vec<Dim> rab = xa - xb, rba = xb - xa;
  const Vec<Dim> gab = kernel_gradient<Dim>(kernel, rab, rab.norm());
  const Vec<Dim> gba = kernel_gradient<Dim>(kernel, rba, rba.norm());
  EXPECT_EQ((gab + gba).norm(), 0.0);
  EXPECT_LT(gab.dot(rab), 0.0);  // points from b towards a decreasing W: along -r_ab
  EXPECT_NEAR(std::abs(gab.dot(rab)) / (gab.norm() * rab.norm()), 1.0, 1e-14);
}

// ERRATA item 1: the corrected quadratic kernel's value and slope at q = 0 and q = 2.
TEST(QuadraticKernel, MatchesCorrectedEquationEight) {
  const double h = 0.02;
  kernels::Quadratic<2> k(h);
  const double alpha = 3.0 / (2.0 * pi * h * h);
  EXPECT_DOUBLE_EQ(k.value(0.0), alpha);
  EXPECT_DOUBLE_EQ(k.value(h), alpha * 0.25);
  EXPECT_DOUBLE_EQ(k.derivative(0.0), -alpha / h);
  EXPECT_NEAR(k.derivative(2.0 * h * (1 - 1e-12)), 0.0, 1e-9 * alpha / h);
}
