// The cell grid and the Verlet neighbour list against brute force, in 2D and 3D, on random and
// jittered-lattice particle sets, including points near and beyond the grid's edge, clustered
// wall-like layers, and periodic axes (minimum images); the lists are checked through the
// cell-order permutation, and for_each_pair against the pairs within the support. The vector
// sweeps' lists, on every instruction set the CPU runs, are the scalar sweeps' entry for entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "impulse/neighbours/pairs.hpp"
#include "instruction_sets.hpp"

using namespace impulse;

namespace {

template <int Dim>
struct Box {
  Vec<Dim> lower, upper;
  Vec<Dim> length() const { return upper - lower; }
};

// Off the origin and with unequal sides, so every axis has its own cell count and the grid's
// strides along y and z differ from its row length. In 3D the neighbour list's cells (half its
// reach, 0.15 or 0.14 below) leave the 0.4 side 5 cells: a particle's 5 x 5 x 5 block spans the
// whole period along z.
template <int Dim>
Box<Dim> test_box() {
  const std::array<double, 3> lower{-0.3, 0.2, 0.1}, length{1.0, 0.8, 0.4};
  Box<Dim> box;
  for (int d = 0; d < Dim; ++d) {
    box.lower[d] = lower[d];
    box.upper[d] = lower[d] + length[d];
  }
  return box;
}

// Uniform points in the box grown by `margin` times its side on every face.
template <int Dim>
std::vector<Vec<Dim>> random_points(std::mt19937& rng, std::size_t n, const Box<Dim>& box, double margin = 0.0) {
  std::vector<Vec<Dim>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) {
      const double l = box.length()[d];
      p[d] = std::uniform_real_distribution<double>(box.lower[d] - margin * l, box.upper[d] + margin * l)(rng);
    }
  return x;
}

// Particles as a scene lays them out: a lattice of spacing dx filling the box, each moved by up
// to 0.3 dx along every axis (so all stay inside, at least 0.2 dx from a face).
template <int Dim>
std::vector<Vec<Dim>> jittered_lattice(std::mt19937& rng, const Box<Dim>& box, double dx) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::array<int, Dim> n;
  int total = 1;
  for (int d = 0; d < Dim; ++d) total *= n[d] = static_cast<int>(std::lround(box.length()[d] / dx));
  std::vector<Vec<Dim>> x(total);
  for (int i = 0; i < total; ++i)
    for (int d = 0, rest = i; d < Dim; rest /= n[d], ++d)
      x[i][d] = box.lower[d] + (rest % n[d] + 0.5 + jitter(rng)) * dx;
  return x;
}

// The square of the distance from a to the nearest image of b: along each periodic axis the
// shorter of the separation and its complement (independently of PeriodicSpace's rounding),
// and which axes that shift crossed.
template <int Dim>
std::pair<double, std::array<bool, Dim>> nearest_image(const Vec<Dim>& a, const Vec<Dim>& b, const Box<Dim>& box,
                                                       const std::array<bool, Dim>& periodic) {
  double distance2 = 0.0;
  std::array<bool, Dim> crossed{};
  for (int d = 0; d < Dim; ++d) {
    double r = a[d] - b[d];
    if (periodic[d]) {
      const double l = box.length()[d];
      for (const double image : {r - l, r + l})
        if (std::abs(image) < std::abs(r)) {
          r = image;
          crossed[d] = true;
        }
    }
    distance2 += r * r;
  }
  return {distance2, crossed};
}

// The lists of `list`'s grid built by the scalar sweeps, and by the vector sweeps on every
// instruction set: the same entries in the same order.
template <int Dim>
void expect_vector_lists_are_scalar_lists(const NeighbourList<Dim>& list, const std::vector<Vec<Dim>>& sorted) {
  NeighbourList<Dim> scalar = list;
  scalar.use_vector_search(false);
  scalar.build(sorted);
  for (const std::int64_t target : impulse::testing::runnable_instruction_sets()) {
    hwy::SetSupportedTargetsForTest(target);
    NeighbourList<Dim> vector = list;
    vector.build(sorted);
    ASSERT_EQ(vector.entries(), scalar.entries()) << hwy::TargetName(target);
    std::size_t differing = 0;
    for (std::size_t n = 0; n < sorted.size(); ++n) {
      const auto a = vector.of(n), b = scalar.of(n);
      differing += !std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
    EXPECT_EQ(differing, 0u) << hwy::TargetName(target) << ": particles whose lists differ";
  }
  hwy::SetSupportedTargetsForTest(0);
}

// Builds the list the way the simulation does (cell order, then build on the sorted copy) and
// checks it against brute force over the original indices: particle order[n]'s list, mapped
// back through order, holds every other particle whose nearest image lies within support +
// skin, once. for_each_pair must visit exactly those within the support, with r2 the
// nearest image's. Returns how many listed pairs cross each periodic axis' seam.
template <int Dim>
std::array<std::size_t, Dim> expect_matches_brute_force(const std::vector<Vec<Dim>>& x, const Box<Dim>& box,
                                                        double support, double skin,
                                                        std::array<bool, Dim> periodic = {}) {
  const bool any_periodic = std::find(periodic.begin(), periodic.end(), true) != periodic.end();
  const boundaries::PeriodicSpace<Dim> space{box.lower, box.length(), periodic};
  NeighbourList<Dim> list = any_periodic ? NeighbourList<Dim>(space, box.lower, box.upper, support, skin)
                                         : NeighbourList<Dim>(box.lower, box.upper, support, skin);
  const std::vector<std::uint32_t> order = list.cell_order(x);
  std::array<std::size_t, Dim> across{};
  EXPECT_EQ(order.size(), x.size());
  std::vector<bool> taken(x.size(), false);
  for (const std::uint32_t i : order) {
    if (i >= x.size() || taken[i]) {
      ADD_FAILURE() << "cell_order is not a permutation: " << i;
      return across;
    }
    taken[i] = true;
  }
  std::vector<Vec<Dim>> sorted(x.size());
  for (std::size_t n = 0; n < order.size(); ++n) sorted[n] = x[order[n]];
  EXPECT_NO_THROW(list.build(sorted));  // throws unless `sorted` is in cell order
  expect_vector_lists_are_scalar_lists(list, sorted);

  const double reach2 = (support + skin) * (support + skin), support2 = support * support;
  std::size_t pairs = 0, within_support = 0;
  for (std::size_t n = 0; n < sorted.size(); ++n) {
    const std::uint32_t i = order[n];
    // Brute force in increasing j, so sorted; the list's and the pass's mapped back and sorted.
    std::vector<std::uint32_t> expected, expected_in_support, found, found_in_support;
    for (std::uint32_t j = 0; j < x.size(); ++j) {
      if (j == i) continue;
      const auto [distance2, crossed] = nearest_image<Dim>(x[i], x[j], box, periodic);
      if (distance2 < reach2) {
        expected.push_back(j);
        for (int d = 0; d < Dim; ++d) across[d] += crossed[d];
      }
      if (distance2 < support2) expected_in_support.push_back(j);
    }
    for (const std::uint32_t m : list.of(n)) found.push_back(order[m]);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << "particle " << i << " at " << x[i].transpose();  // so no duplicates either
    pairs += found.size();

    auto visit_pairs = [&](const auto& pair_space) {
      for_each_pair(pair_space, list, std::span<const Vec<Dim>>(sorted), support2, n,
                    [&](std::uint32_t b, const Vec<Dim>& r_ab, double r2) {
                      found_in_support.push_back(order[b]);
                      EXPECT_EQ(r2, r_ab.squaredNorm());
                      // The same squared separations summed in the same order, so equal to rounding.
                      EXPECT_NEAR(r2, nearest_image<Dim>(x[i], x[order[b]], box, periodic).first,
                                  4 * DBL_EPSILON * support2);
                    });
    };
    if (any_periodic)
      visit_pairs(space);
    else
      visit_pairs(boundaries::OpenSpace<Dim>{});
    std::sort(found_in_support.begin(), found_in_support.end());
    EXPECT_EQ(found_in_support, expected_in_support) << "particle " << i << " at " << x[i].transpose();
    within_support += found_in_support.size();
  }
  EXPECT_EQ(pairs, list.entries());
  EXPECT_GT(within_support, 0u);
  EXPECT_GT(pairs, within_support);  // the skin holds pairs too
  return across;
}

// Per dimension: particle counts and radii that give each particle some tens of listed
// neighbours (about 20 in 2D, 70 to 95 in 3D) while keeping the brute force at a few million
// distances.
template <int Dim>
struct Sizes;
template <>
struct Sizes<2> {
  static constexpr std::size_t points = 1500;
  static constexpr double support = 0.05, skin = 0.01, lattice_spacing = 0.02, wall_spacing = 0.01;
};
template <>
struct Sizes<3> {
  static constexpr std::size_t points = 2000;
  static constexpr double support = 0.12, skin = 0.03, lattice_spacing = 0.05, wall_spacing = 0.04;
};

// The particles of a scene: support 2h with h = 1.3 dx, skin 0.2 dx.
template <int Dim>
constexpr double lattice_support = 2.6 * Sizes<Dim>::lattice_spacing;
template <int Dim>
constexpr double lattice_skin = 0.2 * Sizes<Dim>::lattice_spacing;

// "periodic along x z" for the traces.
template <int Dim>
std::string periodic_axes(const std::array<bool, Dim>& periodic) {
  std::string name = "periodic along";
  for (int d = 0; d < Dim; ++d)
    if (periodic[d]) name += std::string(" ") + "xyz"[d];
  return name == "periodic along" ? "open" : name;
}

}  // namespace

template <class D>
class NeighbourListTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(NeighbourListTest, Dims);

TYPED_TEST(NeighbourListTest, MatchesBruteForceInside) {
  constexpr int Dim = TypeParam::value;
  std::mt19937 rng(7);
  const Box<Dim> box = test_box<Dim>();
  expect_matches_brute_force<Dim>(random_points(rng, Sizes<Dim>::points, box), box, Sizes<Dim>::support,
                                  Sizes<Dim>::skin);
}

TYPED_TEST(NeighbourListTest, MatchesBruteForceOnAJitteredLattice) {
  constexpr int Dim = TypeParam::value;
  std::mt19937 rng(5);
  const Box<Dim> box = test_box<Dim>();
  expect_matches_brute_force<Dim>(jittered_lattice(rng, box, Sizes<Dim>::lattice_spacing), box, lattice_support<Dim>,
                                  lattice_skin<Dim>);
}

// Some points far outside the grid (clamped into its edge cells) and three wall-like layers just
// below its lower x face, a lattice across the other axes.
TYPED_TEST(NeighbourListTest, MatchesBruteForceAcrossTheGridEdge) {
  constexpr int Dim = TypeParam::value;
  std::mt19937 rng(11);
  const Box<Dim> box = test_box<Dim>();
  auto x = random_points(rng, Sizes<Dim>::points * 4 / 5, box, 0.2);
  const double spacing = Sizes<Dim>::wall_spacing;
  std::array<int, Dim> n{};
  int per_layer = 1;
  for (int d = 1; d < Dim; ++d) per_layer *= n[d] = static_cast<int>(std::lround(box.length()[d] / spacing));
  for (int layer = 0; layer < 3; ++layer)
    for (int i = 0; i < per_layer; ++i) {
      Vec<Dim> p;
      p[0] = box.lower[0] - 0.01 - 0.003 * layer;
      for (int d = 1, rest = i; d < Dim; rest /= n[d], ++d) p[d] = box.lower[d] + spacing * (rest % n[d]);
      x.push_back(p);
    }
  expect_matches_brute_force<Dim>(x, box, Sizes<Dim>::support * 1.2, Sizes<Dim>::skin * 1.5);
}

TYPED_TEST(NeighbourListTest, CellOrderIsAPermutation) {
  constexpr int Dim = TypeParam::value;
  std::mt19937 rng(3);
  const Box<Dim> box = test_box<Dim>();
  const auto x = random_points(rng, 500, box, 0.1);
  NeighbourList<Dim> list(box.lower, box.upper, 0.1, 0.02);
  auto order = list.cell_order(x);
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), x.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

TYPED_TEST(NeighbourListTest, AsksForARebuildOnlyBeyondHalfTheSkin) {
  constexpr int Dim = TypeParam::value;
  std::vector<Vec<Dim>> x{Vec<Dim>::Constant(0.5), Vec<Dim>::Constant(0.5)};
  x[1].x() += 0.02;
  NeighbourList<Dim> list(Vec<Dim>::Zero(), Vec<Dim>::Ones(), 0.1, 0.02);
  list.build(x);
  EXPECT_FALSE(list.needs_rebuild(x, 0.0));
  x[0].x() += 0.004;
  EXPECT_FALSE(list.needs_rebuild(x, 0.005));  // 2 (0.004 + 0.005) < 0.02
  EXPECT_TRUE(list.needs_rebuild(x, 0.0065));
  x[0] = Vec<Dim>::Constant(0.5);
  x[0][Dim - 1] += 0.0045;                      // along the last axis
  EXPECT_FALSE(list.needs_rebuild(x, 0.0054));  // 2 (0.0045 + 0.0054) < 0.02
  EXPECT_TRUE(list.needs_rebuild(x, 0.0056));
  x.push_back(Vec<Dim>::Constant(0.1));
  EXPECT_TRUE(list.needs_rebuild(x, 0.0));  // a different particle count
}

// Every combination of periodic axes that matters: each alone in 2D; in 3D x alone, z alone (the
// grid's outermost axis), y and z, and all three. The particles: a jittered lattice, points
// hugging the corner where the seams meet, and uniform random points.
TYPED_TEST(NeighbourListTest, PeriodicMatchesBruteForceWithMinimumImages) {
  constexpr int Dim = TypeParam::value;
  std::vector<std::array<bool, Dim>> cases;
  if constexpr (Dim == 2)
    cases = {{true, false}, {false, true}, {true, true}};
  else
    cases = {{true, false, false}, {false, false, true}, {false, true, true}, {true, true, true}};
  const Box<Dim> box = test_box<Dim>();
  std::mt19937 rng(13);
  auto lattice = jittered_lattice(rng, box, Sizes<Dim>::lattice_spacing);
  for (int i = 0; i < 60; ++i) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = d % 2 == 0 ? box.lower[d] + 1e-4 * i : box.upper[d] - 1e-3 - 1e-4 * i;
    lattice.push_back(p);
  }
  const auto random = random_points(rng, Sizes<Dim>::points, box);
  for (const auto& periodic : cases) {
    SCOPED_TRACE(periodic_axes<Dim>(periodic));
    const auto across_lattice =
        expect_matches_brute_force<Dim>(lattice, box, lattice_support<Dim>, lattice_skin<Dim>, periodic);
    const auto across_random =
        expect_matches_brute_force<Dim>(random, box, Sizes<Dim>::support, Sizes<Dim>::skin, periodic);
    for (int d = 0; d < Dim; ++d) {
      // The wrap is exercised along every periodic axis, and only along those.
      EXPECT_EQ(across_lattice[d] > 100, periodic[d]) << "axis " << d << ": " << across_lattice[d];
      EXPECT_EQ(across_random[d] > 100, periodic[d]) << "axis " << d << ": " << across_random[d];
    }
  }
}

template <class D>
class CellGridTest : public ::testing::Test {};
TYPED_TEST_SUITE(CellGridTest, Dims);

// The cell grid alone, open or periodic along every subset of the axes, 1 to 3 cells per reach:
// every cell's runs cover exactly the cells within cells_per_reach cells of it along every axis
// (wrapped along the periodic ones, cut at the box along the open ones), each once, each run
// within one row along x; cell indices are a bijection onto [0, cell_count).
TYPED_TEST(CellGridTest, RunsCoverTheBlockAroundEveryCell) {
  constexpr int Dim = TypeParam::value;
  const Box<Dim> box = test_box<Dim>();
  std::vector<std::array<bool, Dim>> cases;
  for (int mask = 0; mask < (1 << Dim); ++mask) {
    std::array<bool, Dim> periodic;
    for (int d = 0; d < Dim; ++d) periodic[d] = (mask >> d) & 1;
    cases.push_back(periodic);
  }
  for (const int span : {1, 2, 3})
    for (const auto& periodic : cases) {
      SCOPED_TRACE(::testing::Message() << "cells_per_reach " << span << ", " << periodic_axes<Dim>(periodic));
      const CellGrid<Dim> grid(box.lower, box.upper, 0.05 * span, span, periodic);  // cells 0.05 wide
      // Cells along each axis: the clamped coordinates of the upper corner, plus one.
      const std::array<int, Dim> top = grid.coordinates(box.upper);
      std::array<int, Dim> cells;
      std::size_t count = 1;
      for (int d = 0; d < Dim; ++d) count *= cells[d] = top[d] + 1;
      ASSERT_EQ(count, grid.cell_count());
      std::vector<std::array<int, Dim>> coordinate(count);
      std::vector<bool> taken(count, false);
      for (std::size_t k = 0; k < count; ++k) {
        std::array<int, Dim> c;
        for (int d = 0, rest = static_cast<int>(k); d < Dim; rest /= cells[d], ++d) c[d] = rest % cells[d];
        const std::uint32_t index = grid.index(c);
        ASSERT_LT(index, count);
        ASSERT_FALSE(taken[index]);
        taken[index] = true;
        coordinate[index] = c;
      }
      for (std::size_t k = 0; k < count; ++k) {
        const std::array<int, Dim>& c = coordinate[k];
        std::vector<std::uint32_t> visited, expected;
        grid.for_each_run_around(c, [&](std::uint32_t first, std::uint32_t last) {
          ASSERT_LE(first, last);
          ASSERT_LT(last, count);
          EXPECT_EQ(first / cells[0], last / cells[0]) << "a run leaves its row";
          for (std::uint32_t cell = first; cell <= last; ++cell) visited.push_back(cell);
        });
        std::sort(visited.begin(), visited.end());  // a cell visited twice stays twice
        for (std::uint32_t other = 0; other < count; ++other) {
          bool near = true;
          for (int d = 0; d < Dim; ++d) {
            int gap = std::abs(coordinate[other][d] - c[d]);
            if (periodic[d]) gap = std::min(gap, cells[d] - gap);
            near = near && gap <= span;
          }
          if (near) expected.push_back(other);
        }
        EXPECT_EQ(visited, expected) << "around cell " << k;
      }
    }
}
