// The vector pair passes (fluid/vector_rates.hpp): the packing sweep and the pass over the kept
// pairs, on the layout of vector_lanes-inl.hpp and the terms of vector_pair_terms-inl.hpp.
// Compiled once per instruction set by each translation unit that includes this after
// hwy/highway.h (Highway's -inl convention: the toggle below lets foreach_target.h include it
// again for each set).
#if defined(IMPULSE_VECTOR_PAIR_PASS_INL_) == defined(HWY_TARGET_TOGGLE)
#ifdef IMPULSE_VECTOR_PAIR_PASS_INL_
#undef IMPULSE_VECTOR_PAIR_PASS_INL_
#else
#define IMPULSE_VECTOR_PAIR_PASS_INL_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "impulse/fluid/vector_rates.hpp"
#include "src/fluid/vector_lanes-inl.hpp"
#include "src/fluid/vector_pair_terms-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace impulse::fluid::vector::HWY_NAMESPACE {
#if IMPULSE_VECTOR_LANES

// The pairs of one particle inside the support, packed by the first sweep, in the pass's
// precision T: r_ab by component, |r_ab|^2, b, and (where needed) whether b is fluid. Each holds
// room for one more vector of either precision, which pads the last block with pairs that add
// nothing (r = 0, b = a).
template <int Dim, class T>
struct KeptPairs {
  using Index = std::conditional_t<std::is_same_v<T, double>, std::int64_t, std::int32_t>;  // lanes as wide as T
  std::array<std::vector<T>, Dim> r;
  std::vector<T> r2, fluid_b;
  std::vector<Index> index;
  std::size_t count = 0;

  void reserve(std::size_t size) {
    if (r2.size() >= size) return;
    for (auto& component : r) component.resize(size);
    r2.resize(size);
    fluid_b.resize(size);
    index.resize(size);
  }
};

// The first sweep: b in a's list with |r_ab| < support (and b fluid when a is not).
template <int Dim, class Space, class T>
void keep_pairs_inside(D d, const Space& space, const NeighbourList<Dim>& neighbours, std::span<const Record> places,
                       double support2, std::size_t a, bool need_fluid_b, KeptPairs<Dim, T>& kept) {
  const DI di;
  const D32 d32;
  const std::size_t lanes = hn::Lanes(d);
  const std::span<const std::uint32_t> list = neighbours.of(a);
  const bool fluid_a = places[a][fluid_flag] > 0.0;
  kept.reserve(list.size() + max_lanes_of<T>);
  std::array<V, Dim> x_a;
  for (int k = 0; k < Dim; ++k) x_a[k] = hn::Set(d, places[a][static_cast<std::size_t>(k)]);
  std::size_t count = 0;
  alignas(64) std::array<std::int32_t, max_lanes> padded;
  const PackingTable& packing = PackingTable::instance();
  // The stores below go through these locals, so the compiler need not reload the vectors' data.
  std::array<T*, Dim> r_out;
  for (int k = 0; k < Dim; ++k) r_out[k] = kept.r[k].data();
  T* const r2_out = kept.r2.data();
  T* const fluid_out = kept.fluid_b.data();
  auto* const index_out = kept.index.data();
  for (std::size_t first = 0; first < list.size(); first += lanes) {
    const std::size_t here = std::min(lanes, list.size() - first);
    const auto* indices = reinterpret_cast<const std::int32_t*>(list.data() + first);
    if (here < lanes) {
      std::fill(padded.begin(), padded.end(), static_cast<std::int32_t>(a));
      std::copy_n(indices, here, padded.begin());
      indices = padded.data();
    }
    const hn::Vec<DI> b = hn::PromoteTo(di, hn::LoadU(d32, indices));
    const std::array<V, 4> place_b = load_records(d, places.data(), indices, b);
    std::array<V, Dim> r;
    for (int k = 0; k < Dim; ++k) r[k] = x_a[k] - place_b[static_cast<std::size_t>(k)];
    displace<Dim>(d, space, r);
    const V r2 = dot<Dim>(r, r);
    M keep = hn::And(r2 < hn::Set(d, support2), hn::FirstN(d, here));
    if (!fluid_a) keep = hn::And(keep, place_b[fluid_flag] > hn::Zero(d));
    std::uint8_t bits = 0;
    hn::StoreMaskBits(d, keep, &bits);
    const auto permutation = packing[bits];
    if (need_fluid_b) store_as(d, hn::TableLookupLanes(place_b[fluid_flag], permutation), fluid_out + count);
    for (int k = 0; k < Dim; ++k) store_as(d, hn::TableLookupLanes(r[k], permutation), r_out[k] + count);
    store_as(d, hn::TableLookupLanes(r2, permutation), r2_out + count);
    store_as(di, hn::BitCast(di, hn::TableLookupLanes(hn::BitCast(d, b), permutation)), index_out + count);
    count += static_cast<std::size_t>(__builtin_popcount(bits));
  }
  for (std::size_t lane = 0; lane < max_lanes_of<T>; ++lane) {
    for (auto& component : kept.r) component[count + lane] = 0;
    kept.r2[count + lane] = 0;
    kept.fluid_b[count + lane] = 0;
    kept.index[count + lane] = static_cast<typename KeptPairs<Dim, T>::Index>(a);
  }
  kept.count = count;
}

// What the second sweep reads of b, in records (vector_lanes-inl.hpp) built before the pass:
// in double precision the velocities are read where they are; in single precision they are
// copied, rounded, into records as well.
template <int Dim, class T>
struct NeighbourFields {
  std::span<Record> places;
  std::span<RecordOf<T>> scalars, velocities, viscous_velocities;

  // The calling thread's buffers, kept between passes (no allocation per pass); the threads of
  // the region that fills them see them through the spans, not through thread_local copies.
  static NeighbourFields<Dim, T> make(std::size_t n, bool viscous_is_velocity) {
    thread_local std::vector<Record> place_buffer;
    thread_local std::vector<RecordOf<T>> buffer;
    place_buffer.resize(n);
    const std::size_t copies = std::is_same_v<T, double> ? 1 : viscous_is_velocity ? 2 : 3;
    buffer.resize(copies * n);
    NeighbourFields<Dim, T> f{place_buffer, {buffer.data(), n}, {}, {}};
    if (copies > 1) f.velocities = {buffer.data() + n, n};
    f.viscous_velocities = copies > 2 ? std::span<RecordOf<T>>(buffer.data() + 2 * n, n) : f.velocities;
    return f;
  }
  // Particle i's records, written by one thread each.
  void fill(std::size_t i, const RatesInput<Dim>& in) const {
    places[i] = place_of<Dim>(in.position[i], in.kind[i]);
    scalars[i] = {static_cast<T>(in.density[i]), static_cast<T>(in.pressure[i]), static_cast<T>(in.mass[i]),
                  static_cast<T>(in.sound_speed[i])};
    if (!velocities.empty()) velocities[i] = record_of(in.velocity[i]);
    if (viscous_velocities.data() != velocities.data()) viscous_velocities[i] = record_of(in.viscous_velocity[i]);
  }

 private:
  static RecordOf<T> record_of(const Vec<Dim>& v) {
    RecordOf<T> out{};
    for (int k = 0; k < Dim; ++k) out[static_cast<std::size_t>(k)] = static_cast<T>(v[k]);
    return out;
  }
};

// v_a - v_b on the lanes' neighbours b: from the velocities in double, from the records in single.
template <int Dim, class Tag, class Index, class V = hn::Vec<Tag>>
HWY_INLINE void velocity_difference(Tag d, const std::array<V, Dim>& v_a, const double* v,
                                    std::span<const RecordOf<hn::TFromD<Tag>>> records, const Index* b,
                                    hn::Vec<hn::RebindToSigned<Tag>> b_lanes, std::array<V, Dim>& out) {
  if constexpr (std::is_same_v<hn::TFromD<Tag>, double>) {
    load_vectors<Dim>(d, v, b, component_offset<Dim>(b_lanes), out);
  } else {
    const std::array<V, 4> v_b = load_records(d, records.data(), b, b_lanes);
    for (int k = 0; k < Dim; ++k) out[k] = v_b[static_cast<std::size_t>(k)];
  }
  for (int k = 0; k < Dim; ++k) out[k] = v_a[k] - out[k];
}

// continuity_and_momentum (Momentum) or continuity of rates.hpp, on lanes of kept pairs, with the
// pair terms in precision T (the packing sweep and r_ab in double; sums per particle in T).
template <int Dim, bool Momentum, class Correction, class T, class Kernel, class Viscosity, class Space,
          class Diffusion>
void pair_pass(const Kernel& kernel, const Viscosity& viscosity, const Space& space, const Diffusion& diffusion,
               const NeighbourList<Dim>& neighbours, const RatesInput<Dim>& in, const Vec<Dim>& gravity,
               std::span<double> density_rate, std::span<Vec<Dim>> acceleration_out, std::span<double> viscous_signal) {
  using Tag = LanesOf<T>;
  using VT = hn::Vec<Tag>;
  const Tag d;
  const hn::RebindToSigned<Tag> di;
  const std::size_t lanes = hn::Lanes(d);
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double h = kernel.h;
  const double eta2 = 0.01 * h * h;
  const auto n = static_cast<std::int64_t>(in.position.size());
  if (n == 0) return;
  const double* v = in.velocity.data()->data();
  const double* viscous_v = in.viscous_velocity.data()->data();
  const bool viscous_is_velocity = viscous_v == v;
  const NeighbourFields<Dim, T> fields = NeighbourFields<Dim, T>::make(in.position.size(), viscous_is_velocity);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) fields.fill(static_cast<std::size_t>(i), in);
    KeptPairs<Dim, T> kept;
#pragma omp for schedule(static)
    for (std::int64_t signed_a = 0; signed_a < n; ++signed_a) {
      const auto a = static_cast<std::size_t>(signed_a);
      const bool fluid_a = in.kind[a] == Kind::fluid;
      const bool wall_a = in.kind[a] == Kind::wall;
      const bool diffuse = Diffusion::enabled && fluid_a && (!Momentum || !wall_a);
      keep_pairs_inside<Dim>(D(), space, neighbours, fields.places, support2, a, diffuse, kept);
      std::array<VT, Dim> v_a, acceleration;
      for (int k = 0; k < Dim; ++k) {
        v_a[k] = hn::Set(d, v[a * Dim + static_cast<std::size_t>(k)]);
        acceleration[k] = hn::Zero(d);
      }
      const double rho_a_scalar = in.density[a];
      const VT rho_a = hn::Set(d, rho_a_scalar);
      const VT p_over_rho2_a = hn::Set(d, in.pressure[a] / (rho_a_scalar * rho_a_scalar));
      std::array<VT, Dim * Dim> correction_a;  // L_a, column-major (L = I off the fluid)
      if constexpr (Correction::viscous)
        for (int e = 0; e < Dim * Dim; ++e)
          correction_a[static_cast<std::size_t>(e)] = hn::Set(d, in.correction[a].data()[e]);
      VT rate = hn::Zero(d), signal = hn::Zero(d);
      std::array<const T*, Dim> kept_r;
      for (int k = 0; k < Dim; ++k) kept_r[k] = kept.r[k].data();
      const T* const kept_r2 = kept.r2.data();
      const T* const kept_fluid_b = kept.fluid_b.data();
      const auto* const kept_index = kept.index.data();
      for (std::size_t first = 0; first < kept.count; first += lanes) {
        std::array<VT, Dim> r, grad, v_ab;
        for (int k = 0; k < Dim; ++k) r[k] = hn::LoadU(d, kept_r[k] + first);
        const VT r2 = hn::LoadU(d, kept_r2 + first);
        const auto b = hn::LoadU(di, kept_index + first);
        const VT factor = gradient_factor(d, kernel, hn::Sqrt(r2));
        velocity_difference<Dim>(d, v_a, v, fields.velocities, kept_index + first, b, v_ab);
        for (int k = 0; k < Dim; ++k) grad[k] = factor * r[k];
        const std::array<VT, 4> scalars_b = load_records(d, fields.scalars.data(), kept_index + first, b);
        const VT mass_b = scalars_b[mass];
        rate = hn::MulAdd(mass_b, dot<Dim>(v_ab, grad), rate);  // eq. (6)
        const bool forces = Momentum && !wall_a;
        if (!forces && !diffuse) continue;
        const VT rho_b = scalars_b[density];
        const VT inverse_rho_b = hn::Set(d, 1.0) / rho_b;
        const VT inverse_r2_eta2 = hn::Set(d, 1.0) / (r2 + hn::Set(d, eta2));
        const VT r_dot_grad = dot<Dim>(r, grad);
        if constexpr (Diffusion::enabled)
          if (diffuse) {
            const VT fluid_b = hn::LoadU(d, kept_fluid_b + first);
            const VT term = diffusion_rate<Tag, Dim>(d, diffusion, r, r_dot_grad, inverse_r2_eta2, rho_a, rho_b,
                                                     mass_b * inverse_rho_b);
            rate = rate + hn::IfThenElseZero(fluid_b > hn::Zero(d), term);
          }
        if constexpr (Momentum) {
          if (!forces) continue;
          const VT p_over_rho2_b = scalars_b[pressure] * (inverse_rho_b * inverse_rho_b);
          std::array<VT, Dim> grad_corrected = grad;
          if constexpr (Correction::viscous)
            for (int k = 0; k < Dim; ++k) {
              VT sum = hn::Zero(d);
              for (int j = 0; j < Dim; ++j)
                sum = hn::MulAdd(correction_a[static_cast<std::size_t>(k + j * Dim)], grad[j], sum);
              grad_corrected[k] = sum;
            }
          const std::array<VT, Dim>& grad_pressure = Correction::pressure ? grad_corrected : grad;
          const VT pressure = hn::Neg(mass_b * (p_over_rho2_a + p_over_rho2_b));  // eq. (5)
          for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(pressure, grad_pressure[k], acceleration[k]);
          std::array<VT, Dim> viscous_v_ab = v_ab;  // v_a - (b's viscous velocity), as rates.hpp
          if (!viscous_is_velocity)
            velocity_difference<Dim>(d, v_a, viscous_v, fields.viscous_velocities, kept_index + first, b, viscous_v_ab);
          const std::int64_t* b_in_memory = nullptr;  // for the stress models, which run in double only
          if constexpr (std::is_same_v<T, double>) b_in_memory = kept_index + first;
          add_viscous<Tag, Dim>(
              d, viscosity,
              ViscousPairs<Tag, Dim>{r, viscous_v_ab, grad_corrected, inverse_r2_eta2, rho_a, rho_b, inverse_rho_b,
                                     mass_b, scalars_b[sound_speed], in, a, b_in_memory, b},
              acceleration);
          signal = hn::Max(signal, hn::Abs(hn::Set(d, h) * dot<Dim>(v_ab, r) * inverse_r2_eta2));
        }
      }
      density_rate[a] = static_cast<double>(hn::GetLane(hn::SumOfLanes(d, rate)));
      if constexpr (Momentum) {
        Vec<Dim> sum;
        for (int k = 0; k < Dim; ++k) sum[k] = static_cast<double>(hn::GetLane(hn::SumOfLanes(d, acceleration[k])));
        acceleration_out[a] = fluid_a ? Vec<Dim>(sum + gravity) : wall_a ? Vec<Dim>::Zero() : sum;
        viscous_signal[a] = static_cast<double>(hn::GetLane(hn::MaxOfLanes(d, signal)));
      }
    }
  }
}

// The momentum pair pass for the options in args, in precision T, among the (viscosity,
// correction) pairs the scalar pass is compiled for whose model is pair-only (PairOnly) or not
// (rates.hpp; the other kind compiles nothing: each kind has a translation unit of its own).
template <int Dim, bool PairOnly, class T = double>
void pair_pass_of_family(const PairPassArguments<Dim>& args, const Vec<Dim>& gravity, const RatesOutput<Dim>& out) {
  std::visit(
      [&](const auto& kernel, const auto& viscosity, const auto& correction, const auto& space, const auto& diffusion) {
        using Viscosity = std::decay_t<decltype(viscosity)>;
        using Correction = std::decay_t<decltype(correction)>;
        if constexpr (generic_pair_pass<Viscosity, Correction>() && PairOnlyViscosity<Viscosity> == PairOnly)
          pair_pass<Dim, true, Correction, T>(kernel, viscosity, space, diffusion, args.neighbours, args.in, gravity,
                                              out.density_rate, out.acceleration, out.viscous_signal);
      },
      args.kernel, args.viscosity, args.correction, args.space, args.diffusion);
}

// The continuity sweep in precision T.
template <int Dim, class T = double>
void continuity_of(const PairPassArguments<Dim>& args, std::span<double> density_rate) {
  std::visit(
      [&](const auto& kernel, const auto& space, const auto& diffusion) {
        pair_pass<Dim, false, NoCorrection, T>(kernel, ArtificialViscosity{}, space, diffusion, args.neighbours,
                                               args.in, Vec<Dim>::Zero(), density_rate, {}, {});
      },
      args.kernel, args.space, args.diffusion);
}

#endif  // IMPULSE_VECTOR_LANES

}  // namespace impulse::fluid::vector::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle
