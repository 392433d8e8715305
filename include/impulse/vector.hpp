#pragma once
// Fixed-size vectors of the simulation's dimension. Everything above the scene loader is
// written for a template dimension `Dim` (2 now; 3 is a template argument away).
#include <Eigen/Core>

namespace impulse {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

inline constexpr double pi = 3.14159265358979323846;

}  // namespace impulse
