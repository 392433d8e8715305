#pragma once
// Wendland C2 kernel (Wendland 1995), support 2h:
//   W(q) = alpha (1 - q/2)^4 (2q + 1), alpha = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
#include "impulse/vector.hpp"

namespace impulse::kernels {

template <int Dim>
struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3);
  static constexpr const char* name = "wendland_c2";

  explicit WendlandC2(double smoothing_length)
      : h(smoothing_length),
        inverse_h(1.0 / h),
        alpha(Dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h)) {}

  double support_radius() const { return 2.0 * h; }

  double value(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return alpha * s * s * s * s * (2.0 * q + 1.0);
  }
  // dW/dr = -5 alpha q (1 - q/2)^3 / h
  double derivative(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha / h * q * s * s * s;
  }
  // (dW/dr) / r = -5 alpha (1 - q/2)^3 / h^2: the q cancels, so the gradient needs no division.
  double derivative_over_r(double r) const {
    const double q = r * inverse_h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha * inverse_h * inverse_h * s * s * s;
  }

  double h;
  double inverse_h;
  double alpha;
};

}  // namespace impulse::kernels
