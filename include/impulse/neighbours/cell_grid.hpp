#pragma once
// A uniform grid of cells no smaller than `cell_size` over a fixed box. Along an open axis,
// points outside the box are clamped into the edge cells, which keeps every pair closer than
// one cell in adjacent cells; along a periodic axis the cells tile the period exactly and the
// first and last cells are adjacent.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "impulse/vector.hpp"

namespace impulse {

template <int Dim>
class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(const Vec<Dim>& lower, const Vec<Dim>& upper, double cell_size, std::array<bool, Dim> periodic = {})
      : lower_(lower), periodic_(periodic) {
    for (int d = 0; d < Dim; ++d) {
      const double extent = upper[d] - lower[d];
      if (periodic_[d]) {
        cells_[d] = static_cast<int>(std::floor(extent / cell_size));
        if (cells_[d] < 3) throw std::logic_error("CellGrid: a periodic axis needs at least 3 cells");
        width_[d] = extent / cells_[d];
      } else {
        cells_[d] = std::max(1, static_cast<int>(std::ceil(extent / cell_size)));
        width_[d] = cell_size;
      }
    }
  }

  std::array<int, Dim> coordinates(const Vec<Dim>& x) const {
    std::array<int, Dim> c;
    for (int d = 0; d < Dim; ++d) {
      const double s = std::floor((x[d] - lower_[d]) / width_[d]);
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

  // Calls fn(cell_index) for the cell of c and each of its neighbours once (3^Dim cells,
  // fewer at open edges).
  template <class Fn>
  void for_each_adjacent(const std::array<int, Dim>& c, Fn&& fn) const {
    std::array<std::array<int, 3>, Dim> around;
    std::array<int, Dim> count;
    for (int d = 0; d < Dim; ++d) {
      count[d] = 0;
      for (int k = -1; k <= 1; ++k) {
        int v = c[d] + k;
        if (periodic_[d])
          v = (v + cells_[d]) % cells_[d];
        else if (v < 0 || v >= cells_[d])
          continue;
        around[d][count[d]++] = v;
      }
    }
    if constexpr (Dim == 2) {
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i) fn(index(std::array<int, 2>{around[0][i], around[1][j]}));
    } else {
      for (int k = 0; k < count[2]; ++k)
        for (int j = 0; j < count[1]; ++j)
          for (int i = 0; i < count[0]; ++i)
            fn(index(std::array<int, 3>{around[0][i], around[1][j], around[2][k]}));
    }
  }

 private:
  Vec<Dim> lower_ = Vec<Dim>::Zero();
  std::array<bool, Dim> periodic_{};
  std::array<int, Dim> cells_{};
  std::array<double, Dim> width_{};
};

}  // namespace impulse
