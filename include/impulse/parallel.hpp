#pragma once
// Sweeps over all threads whose results do not depend on the thread count: a first-match
// search, a prefix sum of integers, and a stable counting sort. Each is one parallel region
// (the scan inside the sort shares the sort's region).
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace impulse::parallel {

// The lowest index i < n with found(i), or n (a min-reduction: the same answer for any thread
// count).
template <class Predicate>
std::size_t first_where(std::size_t n, Predicate&& found) {
  const auto count = static_cast<std::int64_t>(n);
  std::int64_t first = count;
#pragma omp parallel for reduction(min : first) schedule(static)
  for (std::int64_t i = 0; i < count; ++i)
    if (found(static_cast<std::size_t>(i))) first = std::min(first, i);
  return static_cast<std::size_t>(first);
}

namespace detail {

// Thread t of `threads` takes the contiguous block [begin, end) of n items.
struct Block {
  std::size_t begin, end;
  Block(std::size_t n, int t, int threads)
      : begin(n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads)),
        end(n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads)) {}
};

// Inside a parallel region, called by every thread: values[k] becomes the sum of values[0..k]
// (an inclusive scan). Each thread sums its block, the block totals are added up in order, and
// each thread then scans its block from its offset; integer sums, so any blocking gives the
// same values. `block_total` holds one entry per thread.
template <class T>
void inclusive_scan_in_region(std::span<T> values, std::vector<T>& block_total) {
  const int t = omp_get_thread_num();
  const int threads = omp_get_num_threads();
  const Block block(values.size(), t, threads);
  T sum = 0;
  for (std::size_t k = block.begin; k < block.end; ++k) sum += values[k];
  block_total[static_cast<std::size_t>(t)] = sum;
#pragma omp barrier
  T offset = 0;
  for (int u = 0; u < t; ++u) offset += block_total[static_cast<std::size_t>(u)];
  for (std::size_t k = block.begin; k < block.end; ++k) offset = values[k] += offset;
#pragma omp barrier
}

}  // namespace detail

// values[k] becomes the sum of values[0..k], on all threads.
template <class T>
void inclusive_scan(std::span<T> values) {
  std::vector<T> block_total(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  detail::inclusive_scan_in_region(values, block_total);
}

// Stable counting sort by key (every key below `keys`): new index m takes old index order[m],
// and the items of key c take the new indices [start[c], start[c + 1]). A stable order is
// unique, so it is the same for any thread count. Each thread counts the keys of its own
// contiguous block of items, the counts are turned into each (key, thread)'s first place (keys
// in order, within a key the threads in order: the items' order), and each thread places its
// block's items in their order.
inline void stable_counting_sort(std::span<const std::uint32_t> key, std::size_t keys,
                                 std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& start) {
  const std::size_t n = key.size();
  const auto max_threads = static_cast<std::size_t>(omp_get_max_threads());
  order.resize(n);
  start.assign(keys + 1, 0);
  // place[t * keys + c]: thread t's count of key c, then its next place for key c.
  std::vector<std::uint32_t> place(max_threads * keys, 0);
  std::vector<std::uint32_t> block_total(max_threads);
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    const int threads = omp_get_num_threads();
    const detail::Block block(n, t, threads);
    std::uint32_t* mine = place.data() + static_cast<std::size_t>(t) * keys;
    for (std::size_t i = block.begin; i < block.end; ++i) ++mine[key[i]];
#pragma omp barrier
    // Per key: each thread's offset within the key, and the key's total (in start[c + 1]).
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < static_cast<std::int64_t>(keys); ++c) {
      std::uint32_t sum = 0;
      for (int u = 0; u < threads; ++u) {
        std::uint32_t& count = place[static_cast<std::size_t>(u) * keys + static_cast<std::size_t>(c)];
        const std::uint32_t before = sum;
        sum += count;
        count = before;
      }
      start[static_cast<std::size_t>(c) + 1] = sum;
    }
    detail::inclusive_scan_in_region(std::span<std::uint32_t>(start), block_total);
    for (std::size_t i = block.begin; i < block.end; ++i)
      order[start[key[i]] + mine[key[i]]++] = static_cast<std::uint32_t>(i);
  }
}

}  // namespace impulse::parallel
