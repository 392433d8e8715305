// The neighbour list's sweeps on SIMD lanes (neighbours/vector_search.hpp), on the lane layout of
// the vector pair passes (src/fluid/vector_lanes-inl.hpp). Highway compiles this file once per
// instruction set (foreach_target.h includes it again for each); HWY_ONCE holds what is built once.
#include "impulse/neighbours/vector_search.hpp"

#include "src/fluid/vector_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/neighbours/vector_search.cpp"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "impulse/parallel.hpp"
#include "src/fluid/vector_lanes-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace impulse::neighbours::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if IMPULSE_VECTOR_LANES
using namespace impulse::fluid::vector::HWY_NAMESPACE;

// The particles' coordinates, one array per axis, with a vector's worth of padding so that the
// last run's loads stay inside (its lanes past the run are masked off). The calling thread's
// buffer, kept between builds.
template <int Dim>
std::array<const double*, Dim> coordinates_of(std::span<const Vec<Dim>> position) {
  thread_local std::vector<double> buffer;
  const std::size_t n = position.size(), stride = n + max_lanes;
  buffer.resize(Dim * stride);
  std::array<double*, Dim> axis;
  for (int k = 0; k < Dim; ++k) {
    axis[k] = buffer.data() + k * stride;
    std::fill_n(axis[k] + n, max_lanes, 0.0);
  }
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i)
    for (int k = 0; k < Dim; ++k) axis[k][i] = position[i][k];
  std::array<const double*, Dim> out;
  for (int k = 0; k < Dim; ++k) out[k] = axis[k];
  return out;
}

// The most runs a search visits: (2 span + 1)^(Dim - 1) rows, each split in two where a periodic x
// wraps, for the grid's largest span (cell_grid.hpp).
template <int Dim>
constexpr std::size_t max_runs = Dim == 2 ? 2 * 7 : 2 * 7 * 7;

// Calls visit(j, bits) for every block of lanes candidates j, j + 1, ... of particle i's runs:
// bit l of `bits` is set where candidate j + l lies within reach (x_j - x_i measured by the
// space, as the scalar sweep) and is not i itself.
template <int Dim, class Space, class Visit>
HWY_INLINE void for_each_block(const CandidateRuns<Dim>& runs, const Space& space,
                               const std::array<const double*, Dim>& x, std::size_t i, Visit&& visit) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  std::array<V, Dim> x_i;
  for (int k = 0; k < Dim; ++k) x_i[k] = hn::Set(d, x[k][i]);
  const V reach2 = hn::Set(d, runs.reach2);
  // The runs' particle ranges first, so that the blocks below are one loop whose sums stay in
  // registers (a callback per run kept them in memory).
  std::array<std::array<std::uint32_t, 2>, max_runs<Dim>> ranges;
  std::size_t range_count = 0;
  runs.grid.for_each_run_around(runs.grid.coordinates(runs.position[i]), [&](std::uint32_t first, std::uint32_t last) {
    ranges[range_count++] = {runs.cell_start[first], runs.cell_start[last + 1]};
  });
  for (std::size_t range = 0; range < range_count; ++range) {
    const std::size_t end = ranges[range][1];
    for (std::size_t j = ranges[range][0]; j < end; j += lanes) {
      std::array<V, Dim> r;
      for (int k = 0; k < Dim; ++k) r[k] = hn::LoadU(d, x[k] + j) - x_i[k];
      displace<Dim>(d, space, r);
      const M within = hn::And(dot<Dim>(r, r) < reach2, hn::FirstN(d, end - j));
      std::uint8_t bits = 0;
      hn::StoreMaskBits(d, within, &bits);
      const std::size_t self = i - j;  // wraps to a large number where i < j
      if (self < lanes) bits = static_cast<std::uint8_t>(bits & ~(1u << self));
      visit(j, static_cast<unsigned>(bits));
    }
  }
}

template <int Dim, class Space>
void lists_in(const CandidateRuns<Dim>& runs, const Space& space, std::vector<std::size_t>& offset,
              std::vector<std::uint32_t>& index) {
  const std::size_t n = runs.position.size();
  const auto count = static_cast<std::int64_t>(n);
  const std::array<const double*, Dim> x = coordinates_of<Dim>(runs.position);
  offset.resize(n + 1);
  offset[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) {
    std::size_t found = 0;
    for_each_block<Dim>(runs, space, x, static_cast<std::size_t>(i), [&](std::size_t, unsigned bits) {
      found += static_cast<std::size_t>(__builtin_popcount(bits));
    });
    offset[i + 1] = found;
  }
  parallel::inclusive_scan(std::span<std::size_t>(offset));
  index.resize(offset[n]);
  const DI di;
  const D d;
  const PackingTable& packing = PackingTable::instance();
  auto* const out = reinterpret_cast<std::int32_t*>(index.data());
  // Lane l's offset l, made once: Iota(di, j) per block went through the stack on AVX2 and
  // stalled the block's permutation on its reload.
  const hn::Vec<DI> lane = hn::Iota(di, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) {
    // A whole vector is stored where it fits before the next particle's list: the lanes past the
    // kept ones land on this particle's later places, which later blocks overwrite. Near the end
    // only the kept lanes are copied, so no thread writes into another's particles.
    std::size_t at = offset[i];
    const std::size_t end = offset[i + 1];
    for_each_block<Dim>(runs, space, x, static_cast<std::size_t>(i), [&](std::size_t j, unsigned bits) {
      const hn::Vec<DI> candidates = hn::Set(di, static_cast<std::int64_t>(j)) + lane;
      const hn::Vec<DI> kept = hn::BitCast(di, hn::TableLookupLanes(hn::BitCast(d, candidates), packing[bits]));
      const auto taken = static_cast<std::size_t>(__builtin_popcount(bits));
      if (end - at >= hn::Lanes(d)) {
        store_as(di, kept, out + at);
      } else {
        alignas(64) std::array<std::int32_t, max_lanes> last{};
        store_as(di, kept, last.data());
        assert(at + taken <= end);
        std::copy_n(last.begin(), taken, out + at);
      }
      at += taken;
    });
  }
}

template <int Dim>
bool lists_of(const CandidateRuns<Dim>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index) {
  if (runs.periodic)
    lists_in<Dim>(runs, *runs.periodic, offset, index);
  else
    lists_in<Dim>(runs, boundaries::OpenSpace<Dim>{}, offset, index);
  return true;
}

bool Lists2(const CandidateRuns<2>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index) {
  return lists_of<2>(runs, offset, index);
}
bool Lists3(const CandidateRuns<3>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index) {
  return lists_of<3>(runs, offset, index);
}

#else

bool Lists2(const CandidateRuns<2>&, std::vector<std::size_t>&, std::vector<std::uint32_t>&) { return false; }
bool Lists3(const CandidateRuns<3>&, std::vector<std::size_t>&, std::vector<std::uint32_t>&) { return false; }

#endif

}  // namespace impulse::neighbours::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace impulse::neighbours {

HWY_EXPORT(Lists2);
HWY_EXPORT(Lists3);

bool vector_lists(const CandidateRuns<2>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index) {
  return HWY_DYNAMIC_DISPATCH(Lists2)(runs, offset, index);
}
bool vector_lists(const CandidateRuns<3>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index) {
  return HWY_DYNAMIC_DISPATCH(Lists3)(runs, offset, index);
}

}  // namespace impulse::neighbours
#endif
