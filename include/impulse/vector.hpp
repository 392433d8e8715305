#pragma once
// Fixed-size vectors of the simulation's dimension. Everything above the scene loader is
// written for a template dimension `Dim` (2 now; 3 is a template argument away).
#include <Eigen/Core>
#include <type_traits>

namespace impulse {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

// A place across gravity (y is up): x in 2D, (x, z) in 3D.
template <int Dim>
using Horizontal = std::conditional_t<Dim == 2, double, Vec<2>>;

// An axial quantity (angular velocity, torque, angular momentum): its z component in 2D, the
// vector in 3D.
template <int Dim>
using Axial = std::conditional_t<Dim == 2, double, Vec<3>>;

template <int Dim>
Axial<Dim> zero_axial() {
  if constexpr (Dim == 2)
    return 0.0;
  else
    return Vec<3>::Zero();
}

// a x b (2D: its z component).
template <int Dim>
Axial<Dim> cross(const Vec<Dim>& a, const Vec<Dim>& b) {
  if constexpr (Dim == 2)
    return a.x() * b.y() - a.y() * b.x();
  else
    return Vec<3>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}

inline constexpr double pi = 3.14159265358979323846;

}  // namespace impulse
