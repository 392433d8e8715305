#pragma once
// Verlet neighbour list built from a cell-linked list (cells of the kernel support plus a skin).
//
// At a rebuild the particles are sorted by cell (counting sort, stable), so neighbours are
// close in memory, then every particle's list holds the particles within support + skin.
// The list stays valid while no particle has moved more than skin/2 since the rebuild: two
// particles then cannot have closed a gap of more than the skin. Passes still test r < support.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/neighbours/cell_grid.hpp"

namespace impulse {

template <int Dim>
class NeighbourList {
 public:
  NeighbourList() = default;
  NeighbourList(const Vec<Dim>& lower, const Vec<Dim>& upper, double support_radius, double skin)
      : grid_(lower, upper, support_radius + skin), support_radius_(support_radius), skin_(skin) {}
  // Periodic along space.axis: the grid wraps and distances are minimum images.
  NeighbourList(const boundaries::PeriodicSpace<Dim>& space, const Vec<Dim>& lower, const Vec<Dim>& upper,
                double support_radius, double skin)
      : grid_(lower, upper, support_radius + skin, space.axis),
        support_radius_(support_radius),
        skin_(skin),
        periodic_(true),
        space_(space) {}

  // True when some particle may have moved far enough, by the end of the coming step, to
  // reach a neighbour that is not in its list. `coming_displacement` bounds that step's motion.
  bool needs_rebuild(std::span<const Vec<Dim>> position, double coming_displacement) const {
    if (position.size() != reference_position_.size()) return true;
    double largest = 0.0;
    const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for reduction(max : largest) schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      largest = std::max(largest, displacement(position[i], reference_position_[i]).squaredNorm());
    return 2.0 * (std::sqrt(largest) + coming_displacement) >= skin_;
  }

  // The permutation that sorts particles by cell: new index n takes old index order[n].
  std::vector<std::uint32_t> cell_order(std::span<const Vec<Dim>> position) const {
    std::vector<std::uint32_t> cell(position.size());
    std::vector<std::uint32_t> start(grid_.cell_count() + 1, 0);
    for (std::size_t i = 0; i < position.size(); ++i) {
      cell[i] = grid_.index(position[i]);
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::uint32_t> order(position.size());
    for (std::size_t i = 0; i < position.size(); ++i)
      order[start[cell[i]]++] = static_cast<std::uint32_t>(i);
    return order;
  }

  // Builds the lists for particles already in cell order (see cell_order).
  void build(std::span<const Vec<Dim>> position) {
    const std::size_t n = position.size();
    reference_position_.assign(position.begin(), position.end());
    cell_start_.assign(grid_.cell_count() + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t c = grid_.index(position[i]);
      if (i > 0 && c < grid_.index(position[i - 1]))
        throw std::logic_error("NeighbourList::build: the particles are not in cell order (see cell_order)");
      ++cell_start_[c + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];

    const double reach2 = (support_radius_ + skin_) * (support_radius_ + skin_);
    offset_.assign(n + 1, 0);
    std::vector<std::vector<std::uint32_t>> chunk(static_cast<std::size_t>(omp_get_max_threads()));
    std::vector<std::size_t> chunk_begin(chunk.size() + 1, n);
#pragma omp parallel
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t begin = n * t / threads, end = n * (t + 1) / threads;
      chunk_begin[t] = begin;
      auto& mine = chunk[t];
      mine.clear();
      for (std::size_t i = begin; i < end; ++i) {
        const Vec<Dim> xi = position[i];
        grid_.for_each_adjacent(grid_.coordinates(xi), [&](std::uint32_t c) {
          for (std::uint32_t j = cell_start_[c]; j < cell_start_[c + 1]; ++j)
            if (j != i && displacement(position[j], xi).squaredNorm() < reach2) mine.push_back(j);
        });
        offset_[i + 1] = mine.size();  // local count for now
      }
    }
    // Turn the per-chunk running counts into global offsets, then gather the chunks in order.
    std::size_t total = 0;
    for (std::size_t t = 0; t < chunk.size(); ++t) {
      const std::size_t begin = chunk_begin[t], end = (t + 1 < chunk.size()) ? chunk_begin[t + 1] : n;
      for (std::size_t i = begin; i < std::min(end, n); ++i) offset_[i + 1] += total;
      total += chunk[t].size();
    }
    index_.resize(total);
    for (std::size_t t = 0, at = 0; t < chunk.size(); ++t) {
      std::copy(chunk[t].begin(), chunk[t].end(), index_.begin() + static_cast<std::ptrdiff_t>(at));
      at += chunk[t].size();
    }
  }

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index_.data() + offset_[i], index_.data() + offset_[i + 1]};
  }

  double support_radius() const { return support_radius_; }
  double skin() const { return skin_; }
  std::size_t entries() const { return index_.size(); }

 private:
  // Only at build and rebuild checks: the passes get the space as a template parameter.
  Vec<Dim> displacement(const Vec<Dim>& a, const Vec<Dim>& b) const {
    return periodic_ ? space_.displacement(a, b) : Vec<Dim>(a - b);
  }

  CellGrid<Dim> grid_;
  double support_radius_ = 0.0;
  double skin_ = 0.0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::size_t> offset_;
  std::vector<std::uint32_t> index_;
  std::vector<Vec<Dim>> reference_position_;
  bool periodic_ = false;
  boundaries::PeriodicSpace<Dim> space_{};
};

}  // namespace impulse
