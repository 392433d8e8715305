#pragma once
// A uniform grid over a fixed box whose cells are 1/`cells_per_reach` of a search reach (or a
// little wider), so the points within one reach of a point lie in the cells within
// `cells_per_reach` cells of its own along every axis. Finer cells cut the candidates a
// search visits (2D: (2s + 1)^2 / s^2 reach^2, 9 for s = 1, 6.25 for s = 2) at the price of more,
// shorter runs of cells. Along an open axis, points outside the box are clamped into the edge
// cells (that only brings cells closer); along a periodic axis the cells tile the period
// exactly and the first and last cells are adjacent.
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
  CellGrid(const Vec<Dim>& lower, const Vec<Dim>& upper, double reach, int cells_per_reach = 1,
           std::array<bool, Dim> periodic = {})
      : lower_(lower), periodic_(periodic), span_(cells_per_reach) {
    if (span_ < 1 || span_ > max_span) throw std::logic_error("CellGrid: cells_per_reach must lie in [1, 3]");
    const double cell_size = reach / span_;
    for (int d = 0; d < Dim; ++d) {
      const double extent = upper[d] - lower[d];
      if (periodic_[d]) {
        cells_[d] = static_cast<int>(std::floor(extent / cell_size));
        if (cells_[d] < 2 * span_ + 1)
          throw std::logic_error("CellGrid: a periodic axis needs at least 2 cells_per_reach + 1 cells");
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
      c[d] = static_cast<int>(std::clamp(s, decltype(s)(0), static_cast<decltype(s)>(cells_[d] - 1)));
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

  // Calls fn(first, last) for every run of cells within cells_per_reach cells of c along every
  // axis; a run is the cells first..last (inclusive) of one row along x, so the points of a run,
  // stored in cell order, are one contiguous range. Each such cell lies in exactly one run.
  template <class Fn>
  void for_each_run_around(const std::array<int, Dim>& c, Fn&& fn) const {
    std::array<std::array<int, 2>, 2> runs;  // [first x, last x]; two where a periodic x wraps
    int run_count = 0;
    const int lo = c[0] - span_, hi = c[0] + span_, nx = cells_[0];
    if (!periodic_[0]) {
      runs[run_count++] = {std::max(lo, 0), std::min(hi, nx - 1)};
    } else if (lo < 0) {
      runs[run_count++] = {lo + nx, nx - 1};
      runs[run_count++] = {0, hi};
    } else if (hi >= nx) {
      runs[run_count++] = {lo, nx - 1};
      runs[run_count++] = {0, hi - nx};
    } else {
      runs[run_count++] = {lo, hi};
    }
    // The rows: the other axes' cells within the span, wrapped or cut at the box.
    std::array<std::array<int, 2 * max_span + 1>, Dim> around{};
    std::array<int, Dim> count{};
    for (int d = 1; d < Dim; ++d)
      for (int k = -span_; k <= span_; ++k) {
        int v = c[d] + k;
        if (periodic_[d])
          v = (v + cells_[d]) % cells_[d];
        else if (v < 0 || v >= cells_[d])
          continue;
        around[d][count[d]++] = v;
      }
    auto row = [&](std::uint32_t row_start) {
      for (int r = 0; r < run_count; ++r) fn(row_start + runs[r][0], row_start + runs[r][1]);
    };
    if constexpr (Dim == 2) {
      for (int j = 0; j < count[1]; ++j) row(static_cast<std::uint32_t>(around[1][j]) * nx);
    } else {
      for (int k = 0; k < count[2]; ++k)
        for (int j = 0; j < count[1]; ++j)
          row((static_cast<std::uint32_t>(around[2][k]) * cells_[1] + around[1][j]) * nx);
    }
  }

 private:
  Vec<Dim> lower_ = Vec<Dim>::Zero();
  std::array<bool, Dim> periodic_{};
  std::array<int, Dim> cells_{};
  std::array<double, Dim> width_{};
  static constexpr int max_span = 3;
  int span_ = 1;
};

}  // namespace impulse
