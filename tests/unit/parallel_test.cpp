// The parallel sweeps give the serial answer for any thread count.
#include "impulse/parallel.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace {

std::vector<std::uint32_t> random_keys(std::size_t n, std::uint32_t keys, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::uint32_t> key(0, keys - 1);
  std::vector<std::uint32_t> k(n);
  for (auto& each : k) each = key(random);
  return k;
}

class EveryThreadCount : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { omp_set_num_threads(GetParam()); }
  void TearDown() override { omp_set_num_threads(omp_get_num_procs()); }
};

TEST_P(EveryThreadCount, CountingSortIsTheStableSort) {
  for (const std::size_t n : {0u, 1u, 7u, 1000u, 50'000u}) {
    const std::uint32_t keys = 97;
    const auto key = random_keys(n, keys, static_cast<unsigned>(n));
    std::vector<std::uint32_t> expected(n);
    std::iota(expected.begin(), expected.end(), 0u);
    std::stable_sort(expected.begin(), expected.end(), [&](auto a, auto b) { return key[a] < key[b]; });
    std::vector<std::uint32_t> order, start;
    impulse::parallel::stable_counting_sort(key, keys, order, start);
    EXPECT_EQ(order, expected) << n << " items";
    ASSERT_EQ(start.size(), std::size_t{keys} + 1);
    for (std::uint32_t c = 0; c < keys; ++c)
      EXPECT_EQ(start[c + 1] - start[c], std::count(key.begin(), key.end(), c)) << "key " << c;
    EXPECT_EQ(start[keys], n);
  }
}

TEST_P(EveryThreadCount, InclusiveScanIsThePartialSum) {
  for (const std::size_t n : {0u, 1u, 3u, 10'001u}) {
    auto values = random_keys(n, 1000, 7);
    std::vector<std::uint32_t> expected(n);
    std::partial_sum(values.begin(), values.end(), expected.begin());
    impulse::parallel::inclusive_scan(std::span<std::uint32_t>(values));
    EXPECT_EQ(values, expected) << n << " items";
  }
}

TEST_P(EveryThreadCount, FirstWhereFindsTheLowestIndex) {
  const auto key = random_keys(10'000, 50, 3);
  const auto first = impulse::parallel::first_where(key.size(), [&](std::size_t i) { return key[i] == 17; });
  EXPECT_EQ(first, static_cast<std::size_t>(std::find(key.begin(), key.end(), 17u) - key.begin()));
  EXPECT_EQ(impulse::parallel::first_where(key.size(), [](std::size_t) { return false; }), key.size());
}

INSTANTIATE_TEST_SUITE_P(Threads, EveryThreadCount, ::testing::Values(1, 2, 3, 5));

}  // namespace
