#pragma once
// A uniform grid of square (cubic) cells over a fixed box. Points outside the box are clamped
// into the edge cells, which keeps every pair closer than one cell in adjacent cells.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "impulse/vector.hpp"

namespace impulse {

template <int Dim>
class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(const Vec<Dim>& lower, const Vec<Dim>& upper, double cell_size)
      : lower_(lower), cell_size_(cell_size) {
    for (int d = 0; d < Dim; ++d)
      cells_[d] = std::max(1, static_cast<int>(std::ceil((upper[d] - lower[d]) / cell_size)));
  }

  std::array<int, Dim> coordinates(const Vec<Dim>& x) const {
    std::array<int, Dim> c;
    for (int d = 0; d < Dim; ++d) {
      const double s = std::floor((x[d] - lower_[d]) / cell_size_);
      c[d] = static_cast<int>(std::clamp(s, 0.0, static_cast<double>(cells_[d] - 1)));
    }
    return c;
  }

  std::uint32_t index(const std::array<int, Dim>& c) const {
    std::uint32_t linear = 0;
    for (int d = Dim - 1; d >= 0; --d) linear = linear * cells_[d] + c[d];
    return linear;
  }

  std::uint32_t index(const Vec<Dim>& x) const { return index(coordinates(x)); }

  std::size_t cell_count() const {
    std::size_t n = 1;
    for (int d = 0; d < Dim; ++d) n *= cells_[d];
    return n;
  }

  // Calls fn(cell_index) for the cell of c and its neighbours (3^Dim cells, fewer at edges),
  // in increasing index order.
  template <class Fn>
  void for_each_adjacent(const std::array<int, Dim>& c, Fn&& fn) const {
    if constexpr (Dim == 2) {
      for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, cells_[1] - 1); ++y)
        for (int x = std::max(c[0] - 1, 0); x <= std::min(c[0] + 1, cells_[0] - 1); ++x)
          fn(index(std::array<int, Dim>{x, y}));
    } else {
      for (int z = std::max(c[2] - 1, 0); z <= std::min(c[2] + 1, cells_[2] - 1); ++z)
        for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, cells_[1] - 1); ++y)
          for (int x = std::max(c[0] - 1, 0); x <= std::min(c[0] + 1, cells_[0] - 1); ++x)
            fn(index(std::array<int, Dim>{x, y, z}));
    }
  }

  double cell_size() const { return cell_size_; }

 private:
  Vec<Dim> lower_ = Vec<Dim>::Zero();
  double cell_size_ = 1.0;
  std::array<int, Dim> cells_{};
};

}  // namespace impulse
