// The vector passes' data layout (fluid/vector_rates.hpp): lane types, loads of a neighbour's
// vectors and records, the minimum image, the packing table. Compiled once per instruction set
// (Highway's -inl convention, as vector_pair_pass-inl.hpp).
#if defined(IMPULSE_VECTOR_LANES_INL_) == defined(HWY_TARGET_TOGGLE)
#ifdef IMPULSE_VECTOR_LANES_INL_
#undef IMPULSE_VECTOR_LANES_INL_
#else
#define IMPULSE_VECTOR_LANES_INL_
#endif

#include <hwy/highway.h>

#include <array>
#include <cstdint>
#include <type_traits>

#include "impulse/fluid/vector_rates.hpp"

HWY_BEFORE_NAMESPACE();
namespace impulse::fluid::vector::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The sets with lanes; the baseline (EMU128, SCALAR) compiles none of this.
#define IMPULSE_VECTOR_LANES (HWY_TARGET != HWY_EMU128 && HWY_TARGET != HWY_SCALAR)
#if IMPULSE_VECTOR_LANES

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;
using DI = hn::RebindToSigned<D>;         // 64-bit lanes of neighbour indices
using D32 = hn::Rebind<std::int32_t, D>;  // the list's 32-bit indices, as many
constexpr std::size_t max_lanes = HWY_LANES(double);

// The lanes of the pass in precision T (the packing sweep always runs on D).
template <class T>
using LanesOf = hn::ScalableTag<T>;
template <class T>
constexpr std::size_t max_lanes_of = HWY_LANES(T);

template <int Dim, class Vector>
Vector dot(const std::array<Vector, Dim>& a, const std::array<Vector, Dim>& b) {
  Vector sum = a[0] * b[0];
  for (int k = 1; k < Dim; ++k) sum = sum + a[k] * b[k];
  return sum;
}

// Offsets of component 0 of Vec<Dim> entries: index * Dim (AVX2 has no 64-bit multiply).
template <int Dim>
hn::Vec<DI> component_offset(hn::Vec<DI> index) {
  return Dim == 2 ? index + index : index + index + index;
}

// The components of the Vec<Dim> entries b (one per lane) of `base`, a vector per component. In
// 2D on 128- and 256-bit vectors: one 128-bit load per entry and two interleaves, which beats
// two gathers (AVX2's gathers are slow on some CPUs, SSE4 has none); a gather otherwise.
template <int Dim, class Index>
HWY_INLINE void load_vectors(D d, const double* base, const Index* b, hn::Vec<DI> offset, std::array<V, Dim>& out) {
  if constexpr (Dim == 2 && (max_lanes == 2 || max_lanes == 4)) {
    const hn::Full128<double> d2;
    if constexpr (max_lanes == 4) {
      const V low = hn::Combine(d, hn::LoadU(d2, base + 2 * b[2]), hn::LoadU(d2, base + 2 * b[0]));
      const V high = hn::Combine(d, hn::LoadU(d2, base + 2 * b[3]), hn::LoadU(d2, base + 2 * b[1]));
      out[0] = hn::InterleaveLower(d, low, high);  // [x0 x1 | x2 x3]
      out[1] = hn::InterleaveUpper(d, low, high);  // [y0 y1 | y2 y3]
    } else {
      const V first = hn::LoadU(d2, base + 2 * b[0]), second = hn::LoadU(d2, base + 2 * b[1]);
      out[0] = hn::InterleaveLower(d, first, second);
      out[1] = hn::InterleaveUpper(d, first, second);
    }
  } else {
    for (int k = 0; k < Dim; ++k) out[k] = hn::GatherIndex(d, base + k, offset);
  }
}

// Per particle, what the pair terms read of a neighbour, in records of four numbers side by side,
// so that a neighbour's record is one load: its place (position; in 2D a zero; 1 where the
// particle is fluid, else 0), its scalars, and (single precision only) its velocity.
template <class T>
using RecordOf = std::array<T, 4>;
using Record = RecordOf<double>;
enum Place : std::size_t { fluid_flag = 3 };
enum Scalar : std::size_t { density = 0, pressure = 1, mass = 2, sound_speed = 3 };

// A particle's place record.
template <int Dim>
Record place_of(const Vec<Dim>& x, Kind kind) {
  Record place{};
  for (int k = 0; k < Dim; ++k) place[static_cast<std::size_t>(k)] = x[k];
  place[fluid_flag] = kind == Kind::fluid ? 1.0 : 0.0;
  return place;
}

// Field k of the records b (one per lane), a vector per field: on 128- and 256-bit vectors by
// loads and a transpose, else by gathers.
template <class Tag, class Index>
HWY_INLINE std::array<hn::Vec<Tag>, 4> load_records(Tag d, const RecordOf<hn::TFromD<Tag>>* records, const Index* b,
                                                    hn::Vec<hn::RebindToSigned<Tag>> b_lanes) {
  using T = hn::TFromD<Tag>;
  using Vector = hn::Vec<Tag>;
  constexpr std::size_t lanes = max_lanes_of<T>;
  const T* base = records->data();
  if constexpr (std::is_same_v<T, double> && lanes == 4) {
    const Vector s0 = hn::LoadU(d, base + 4 * b[0]), s1 = hn::LoadU(d, base + 4 * b[1]);
    const Vector s2 = hn::LoadU(d, base + 4 * b[2]), s3 = hn::LoadU(d, base + 4 * b[3]);
    const Vector even01 = hn::InterleaveLower(d, s0, s1),
                 odd01 = hn::InterleaveUpper(d, s0, s1);  // [f0 f0 | f2 f2], [f1 f1 | f3 f3]
    const Vector even23 = hn::InterleaveLower(d, s2, s3), odd23 = hn::InterleaveUpper(d, s2, s3);
    return {hn::ConcatLowerLower(d, even23, even01), hn::ConcatLowerLower(d, odd23, odd01),
            hn::ConcatUpperUpper(d, even23, even01), hn::ConcatUpperUpper(d, odd23, odd01)};
  } else if constexpr (std::is_same_v<T, double> && lanes == 2) {
    const Vector first_low = hn::LoadU(d, base + 4 * b[0]), first_high = hn::LoadU(d, base + 4 * b[0] + 2);
    const Vector second_low = hn::LoadU(d, base + 4 * b[1]), second_high = hn::LoadU(d, base + 4 * b[1] + 2);
    return {hn::InterleaveLower(d, first_low, second_low), hn::InterleaveUpper(d, first_low, second_low),
            hn::InterleaveLower(d, first_high, second_high), hn::InterleaveUpper(d, first_high, second_high)};
  } else if constexpr (std::is_same_v<T, float> && (lanes == 4 || lanes == 8)) {
    // Row i holds records i (and i + 4 in the upper block); a 4 x 4 transpose in each 128-bit
    // block: 32-bit interleaves pair the rows, 64-bit ones finish the columns.
    const hn::Full128<float> d4;
    auto row = [&](std::size_t i) {
      if constexpr (lanes == 8)
        return hn::Combine(d, hn::LoadU(d4, base + 4 * b[i + 4]), hn::LoadU(d4, base + 4 * b[i]));
      else
        return hn::LoadU(d, base + 4 * b[i]);
    };
    const Vector r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    const hn::Repartition<double, Tag> d64;
    const auto f01 = hn::BitCast(d64, hn::InterleaveLower(d, r0, r1)),
               f23 = hn::BitCast(d64, hn::InterleaveLower(d, r2, r3));
    const auto g01 = hn::BitCast(d64, hn::InterleaveUpper(d, r0, r1)),
               g23 = hn::BitCast(d64, hn::InterleaveUpper(d, r2, r3));
    return {hn::BitCast(d, hn::InterleaveLower(d64, f01, f23)), hn::BitCast(d, hn::InterleaveUpper(d64, f01, f23)),
            hn::BitCast(d, hn::InterleaveLower(d64, g01, g23)), hn::BitCast(d, hn::InterleaveUpper(d64, g01, g23))};
  } else {
    const auto offset = hn::ShiftLeft<2>(b_lanes);
    return {hn::GatherIndex(d, base, offset), hn::GatherIndex(d, base + 1, offset),
            hn::GatherIndex(d, base + 2, offset), hn::GatherIndex(d, base + 3, offset)};
  }
}

// r_a - r_b as the space measures it (boundaries/periodic.hpp).
template <int Dim>
void displace(D, const boundaries::OpenSpace<Dim>&, std::array<V, Dim>&) {}
template <int Dim>
void displace(D d, const boundaries::PeriodicSpace<Dim>& space, std::array<V, Dim>& r) {
  for (int k = 0; k < Dim; ++k)
    if (space.axis[k]) {
      const V length = hn::Set(d, space.length[k]);
      r[k] = r[k] - length * hn::Round(r[k] / length);
    }
}

// For each set of kept lanes (the mask's bits), the permutation that moves them to the front:
// packing by table lookup, which Highway's CompressStore does for 64-bit lanes on AVX2 only
// after copying its own table to the stack at every call.
class PackingTable {
 public:
  using Permutation = decltype(hn::SetTableIndices(D(), static_cast<const std::int64_t*>(nullptr)));

  PackingTable() {
    const D d;
    const std::size_t lanes = hn::Lanes(d);
    for (unsigned bits = 0; bits < (1u << lanes); ++bits) {
      std::array<std::int64_t, max_lanes> order{};
      std::size_t kept = 0;
      for (std::size_t lane = 0; lane < lanes; ++lane)
        if ((bits >> lane) & 1u) order[kept++] = static_cast<std::int64_t>(lane);
      permutation_[bits] = hn::SetTableIndices(d, order.data());
    }
  }
  const Permutation& operator[](unsigned bits) const { return permutation_[bits]; }
  static const PackingTable& instance() {
    static const PackingTable table;
    return table;
  }

 private:
  std::array<Permutation, (1u << max_lanes)> permutation_;  // a static object: aligned as its lanes need
};

// The lanes of v stored as T at out (rounded to float in single precision).
inline void store_as(D d, V v, double* out) { hn::StoreU(v, d, out); }
inline void store_as(D, V v, float* out) {
  const hn::Rebind<float, D> df;
  hn::StoreU(hn::DemoteTo(df, v), df, out);
}
inline void store_as(DI di, hn::Vec<DI> b, std::int64_t* out) { hn::StoreU(b, di, out); }
inline void store_as(DI, hn::Vec<DI> b, std::int32_t* out) {
  const hn::Repartition<std::int32_t, DI> words;
  const hn::Vec<decltype(words)> halves = hn::BitCast(words, b);  // the indices are the even (low) halves
  hn::StoreU(hn::LowerHalf(D32(), hn::ConcatEven(words, halves, halves)), D32(), out);
}

#endif  // IMPULSE_VECTOR_LANES

}  // namespace impulse::fluid::vector::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle
