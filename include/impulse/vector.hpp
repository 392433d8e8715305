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

inline constexpr double pi = 3.14159265358979323846;

}  // namespace impulse
