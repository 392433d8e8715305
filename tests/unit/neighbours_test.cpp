// The Verlet neighbour list against brute force on random particle sets, including points
// near and beyond the grid's edge and clustered wall-like rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "impulse/neighbours/neighbour_list.hpp"

using namespace impulse;

namespace {

std::vector<Vec<2>> random_points(std::mt19937& rng, std::size_t n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Vec<2>> x(n);
  for (auto& p : x) p = Vec<2>(u(rng), u(rng));
  return x;
}

void expect_matches_brute_force(std::vector<Vec<2>> x, double support, double skin) {
  NeighbourList<2> list(Vec<2>(0, 0), Vec<2>(1, 1), support, skin);
  const auto order = list.cell_order(x);
  ASSERT_EQ(order.size(), x.size());
  std::vector<Vec<2>> sorted(x.size());
  for (std::size_t n = 0; n < order.size(); ++n) sorted[n] = x[order[n]];
  list.build(sorted);
  const double reach = support + skin;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    std::set<std::uint32_t> expected, found;
    for (std::size_t j = 0; j < sorted.size(); ++j)
      if (j != i && (sorted[i] - sorted[j]).norm() < reach) expected.insert(static_cast<std::uint32_t>(j));
    for (auto j : list.of(i)) EXPECT_TRUE(found.insert(j).second) << "duplicate neighbour";
    EXPECT_EQ(found, expected) << "particle " << i << " at " << sorted[i].transpose();
    pairs += found.size();
  }
  EXPECT_EQ(pairs, list.entries());
  EXPECT_GT(pairs, 0u);
}

}  // namespace

TEST(NeighbourList, MatchesBruteForceInside) {
  std::mt19937 rng(7);
  expect_matches_brute_force(random_points(rng, 1500, 0.0, 1.0), 0.05, 0.01);
}

TEST(NeighbourList, MatchesBruteForceAcrossTheGridEdge) {
  std::mt19937 rng(11);
  auto x = random_points(rng, 1200, -0.2, 1.2);  // some far outside the grid: clamped to edge cells
  for (int i = 0; i < 100; ++i) x.emplace_back(-0.01 - 0.003 * (i % 3), 0.01 * i);  // wall rows
  expect_matches_brute_force(x, 0.06, 0.015);
}

TEST(NeighbourList, CellOrderIsAPermutation) {
  std::mt19937 rng(3);
  const auto x = random_points(rng, 500, 0.0, 1.0);
  NeighbourList<2> list(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, 0.02);
  auto order = list.cell_order(x);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

TEST(NeighbourList, AsksForARebuildOnlyBeyondHalfTheSkin) {
  std::vector<Vec<2>> x{Vec<2>(0.5, 0.5), Vec<2>(0.52, 0.5)};
  NeighbourList<2> list(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, 0.02);
  list.build(x);
  EXPECT_FALSE(list.needs_rebuild(x, 0.0));
  x[0].x() += 0.004;
  EXPECT_FALSE(list.needs_rebuild(x, 0.005));  // 2 (0.004 + 0.005) < 0.02
  EXPECT_TRUE(list.needs_rebuild(x, 0.0065));
  x.emplace_back(0.1, 0.1);
  EXPECT_TRUE(list.needs_rebuild(x, 0.0));  // a different particle count
}

TEST(NeighbourList, PeriodicMatchesBruteForceWithMinimumImages) {
  std::mt19937 rng(13);
  auto x = random_points(rng, 1500, 0.0, 1.0);
  for (int i = 0; i < 60; ++i) x.emplace_back(1e-4 * i, 0.999 - 1e-4 * i);  // hugging the corner seam
  boundaries::PeriodicSpace<2> space{Vec<2>(0, 0), Vec<2>(1, 1), {true, true}};
  const double support = 0.06, skin = 0.01;
  NeighbourList<2> list(space, Vec<2>(0, 0), Vec<2>(1, 1), support, skin);
  const auto order = list.cell_order(x);
  std::vector<Vec<2>> sorted(x.size());
  for (std::size_t n = 0; n < order.size(); ++n) sorted[n] = x[order[n]];
  list.build(sorted);
  std::size_t across_seam = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    std::set<std::uint32_t> expected, found(list.of(i).begin(), list.of(i).end());
    for (std::size_t j = 0; j < sorted.size(); ++j) {
      if (j == i || space.displacement(sorted[i], sorted[j]).norm() >= support + skin) continue;
      expected.insert(static_cast<std::uint32_t>(j));
      across_seam += (sorted[i] - sorted[j]).norm() >= support + skin;
    }
    EXPECT_EQ(found, expected) << "particle " << i << " at " << sorted[i].transpose();
  }
  EXPECT_GT(across_seam, 100u);  // the test does exercise the wrap
}
