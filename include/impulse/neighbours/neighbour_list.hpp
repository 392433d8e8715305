#pragma once
// Verlet neighbour list built from a cell-linked list (cells half as wide as the reach, kernel
// support plus skin: the 5 x 5 cells around a particle cover (2.5 R)^2 against the (3 R)^2 of
// 3 x 3 cells of the whole reach R, 30 % fewer candidates).
//
// At a rebuild the particles are sorted by cell (counting sort, stable), so neighbours are
// close in memory, then every particle's list holds the particles within support + skin.
// The list stays valid while no particle has moved more than skin/2 since the rebuild: two
// particles then cannot have closed a gap of more than the skin. Passes still test r < support.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/neighbours/cell_grid.hpp"
#include "impulse/neighbours/vector_search.hpp"
#include "impulse/parallel.hpp"

namespace impulse {

template <int Dim>
class NeighbourList {
 public:
  NeighbourList() = default;
  NeighbourList(const Vec<Dim>& lower, const Vec<Dim>& upper, double support_radius, double skin)
      : grid_(lower, upper, support_radius + skin, cells_per_reach), support_radius_(support_radius), skin_(skin) {}
  // Periodic along space.axis: the grid wraps and distances are minimum images.
  NeighbourList(const boundaries::PeriodicSpace<Dim>& space, const Vec<Dim>& lower, const Vec<Dim>& upper,
                double support_radius, double skin)
      : grid_(lower, upper, support_radius + skin, cells_per_reach, space.axis),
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
    std::vector<std::uint32_t> order, start;
    parallel::stable_counting_sort(cell_indices(position), grid_.cell_count(), order, start);
    return order;
  }

  // Builds the lists for particles already in cell order (see cell_order).
  void build(std::span<const Vec<Dim>> position) {
    const std::size_t n = position.size();
    reference_position_.assign(position.begin(), position.end());
    const std::vector<std::uint32_t> cell = cell_indices(position);
    if (parallel::first_where(n, [&](std::size_t i) { return i > 0 && cell[i] < cell[i - 1]; }) != n)
      throw std::logic_error("NeighbourList::build: the particles are not in cell order (see cell_order)");
    // cell_start_[c] is the first particle in a cell >= c: particle i is it for the cells after
    // its predecessor's cell up to its own (and the end, n, for the cells after the last one),
    // so every entry is written once.
    const auto cells = static_cast<std::uint32_t>(grid_.cell_count());
    cell_start_.resize(std::size_t{cells} + 1);
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i <= count; ++i) {
      const std::uint32_t from = i == 0 ? 0 : cell[i - 1] + 1;
      const std::uint32_t to = i == count ? cells : cell[i];
      for (std::uint32_t c = from; c <= to; ++c) cell_start_[c] = static_cast<std::uint32_t>(i);
    }

    // Two sweeps over the same candidates: count, then fill the exact-size list in place (no
    // per-thread copies, so the list's memory is its entries once). On SIMD lanes where the CPU
    // has them (vector_search.hpp: the same lists); the scalar sweeps below are the reference.
    const double reach2 = (support_radius_ + skin_) * (support_radius_ + skin_);
    const neighbours::CandidateRuns<Dim> runs{grid_, cell_start_, position, periodic_ ? &space_ : nullptr, reach2};
    if (vector_search_ && neighbours::vector_lists(runs, offset_, index_)) return;
    // About half the candidates lie within reach, at random, so a branch on it would be
    // mispredicted about every other candidate: both sweeps add the test's outcome instead.
    auto for_each_candidate = [&](std::size_t i, auto&& visit) {
      const Vec<Dim> xi = position[i];
      grid_.for_each_run_around(grid_.coordinates(xi), [&](std::uint32_t first, std::uint32_t last) {
        for (std::uint32_t j = cell_start_[first]; j < cell_start_[last + 1]; ++j)
          visit(j, static_cast<std::size_t>((j != i) & (displacement(position[j], xi).squaredNorm() < reach2)));
      });
    };
    offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      std::size_t found = 0;
      for_each_candidate(static_cast<std::size_t>(i), [&](std::uint32_t, std::size_t within) { found += within; });
      offset_[i + 1] = found;
    }
    parallel::inclusive_scan(std::span<std::size_t>(offset_));
    index_.resize(offset_[n]);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      // Every candidate is written at the next free place and kept only if within reach; the
      // place past particle i's last entry is the next particle's, so writes stop there (a
      // branch taken once per particle).
      std::size_t at = offset_[i];
      const std::size_t end = offset_[i + 1];
      for_each_candidate(static_cast<std::size_t>(i), [&](std::uint32_t j, std::size_t within) {
        if (at < end) index_[at] = j;
        at += within;
      });
    }
  }

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index_.data() + offset_[i], index_.data() + offset_[i + 1]};
  }

  // The scalar sweeps instead of the vector ones (the same lists): the reference, for tests and
  // for `/limits/pair_passes: "scalar"`.
  void use_vector_search(bool on) { vector_search_ = on; }
  // Whether build() tries the vector sweeps first (they run where the CPU has lanes).
  bool vector_search() const { return vector_search_; }

  double support_radius() const { return support_radius_; }
  double skin() const { return skin_; }
  std::size_t entries() const { return index_.size(); }

 private:
  std::vector<std::uint32_t> cell_indices(std::span<const Vec<Dim>> position) const {
    std::vector<std::uint32_t> cell(position.size());
    const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) cell[i] = grid_.index(position[i]);
    return cell;
  }

  // Only at build and rebuild checks: the passes get the space as a template parameter.
  Vec<Dim> displacement(const Vec<Dim>& a, const Vec<Dim>& b) const {
    return periodic_ ? space_.displacement(a, b) : Vec<Dim>(a - b);
  }

  static constexpr int cells_per_reach = 2;
  CellGrid<Dim> grid_;
  double support_radius_ = 0.0;
  double skin_ = 0.0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::size_t> offset_;
  std::vector<std::uint32_t> index_;
  std::vector<Vec<Dim>> reference_position_;
  bool periodic_ = false;
  boundaries::PeriodicSpace<Dim> space_{};
  bool vector_search_ = true;
};

}  // namespace impulse
