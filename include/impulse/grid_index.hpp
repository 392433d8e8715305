#pragma once
// Walking the integer points of a box of a grid (cells, lattice sites) in one order.
#include <array>
#include <cstddef>

namespace impulse {

// Steps `index` to the next point of the box first..last (inclusive on every axis) with x
// fastest and the last axis slowest; false, with `index` back at `first`, after the last point.
// Start from index = first, with first <= last on every axis.
template <class Int, std::size_t N>
bool next_index(std::array<Int, N>& index, const std::array<Int, N>& first, const std::array<Int, N>& last) {
  for (std::size_t d = 0; d < N; ++d) {
    if (index[d] < last[d]) {
      ++index[d];
      return true;
    }
    index[d] = first[d];
  }
  return false;
}

}  // namespace impulse
