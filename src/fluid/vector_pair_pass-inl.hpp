// The vector pair passes' templates (fluid/vector_rates.hpp), compiled once per instruction set
// by each translation unit that includes this after hwy/highway.h (Highway's -inl convention:
// the toggle below lets foreach_target.h include it again for each set). The sum of the terms
// is that of rates.hpp, term by term; the comments name the scalar code each mirrors.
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

// F = (dW/dr) / r on lanes inside the support (kernels/*.hpp, the same formulas).
template <int Dim>
V gradient_factor(D d, const kernels::WendlandC2<Dim>& k, V r) {
  const V s = hn::Set(d, 1.0) - hn::Set(d, 0.5) * (r * hn::Set(d, k.inverse_h));
  return hn::Set(d, -5.0 * k.alpha * k.inverse_h * k.inverse_h) * s * s * s;
}
template <int Dim>
V gradient_factor(D d, const kernels::CubicSpline<Dim>& k, V r) {
  const V q = r * hn::Set(d, k.inverse_h);
  const V scale = hn::Set(d, k.alpha * k.inverse_h * k.inverse_h);
  const V inner = scale * (hn::Set(d, -3.0) + hn::Set(d, 2.25) * q);
  const V s = hn::Set(d, 2.0) - q;
  const V outer = hn::Neg(scale) * hn::Set(d, 0.75) * s * s / q;
  return hn::IfThenElse(q < hn::Set(d, 1.0), inner, outer);
}
template <int Dim>
V gradient_factor(D d, const kernels::Quadratic<Dim>& k, V r) {
  const V q = r * hn::Set(d, k.inverse_h);
  const V f = hn::Set(d, k.alpha * k.inverse_h * k.inverse_h) * (hn::Set(d, 0.5) - hn::Set(d, 1.0) / q);
  return hn::IfThenElseZero(r > hn::Zero(d), f);  // 0 at r = 0, as kernel_gradient_factor
}

template <int Dim>
V dot(const std::array<V, Dim>& a, const std::array<V, Dim>& b) {
  V sum = a[0] * b[0];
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
void load_vectors(D d, const double* base, const Index* b, hn::Vec<DI> offset, std::array<V, Dim>& out) {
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

// Per particle, what the pair terms read of a neighbour, in records of four doubles side by side,
// so that a neighbour's record is one load: its place (position; in 2D a zero; 1 where the
// particle is fluid, else 0) and its scalars.
using Record = std::array<double, 4>;
enum Place : std::size_t { fluid_flag = 3 };
enum Scalar : std::size_t { density = 0, pressure = 1, mass = 2, sound_speed = 3 };

// Field k of the records b (one per lane), a vector per field: on 256- and 128-bit vectors by
// loads and a transpose, else by gathers.
template <class Index>
std::array<V, 4> load_records(D d, const Record* records, const Index* b, hn::Vec<DI> b_lanes) {
  const auto* base = reinterpret_cast<const double*>(records);
  if constexpr (max_lanes == 4) {
    const V s0 = hn::LoadU(d, base + 4 * b[0]), s1 = hn::LoadU(d, base + 4 * b[1]);
    const V s2 = hn::LoadU(d, base + 4 * b[2]), s3 = hn::LoadU(d, base + 4 * b[3]);
    const V even01 = hn::InterleaveLower(d, s0, s1),
            odd01 = hn::InterleaveUpper(d, s0, s1);  // [f0 f0 | f2 f2], [f1 f1 | f3 f3]
    const V even23 = hn::InterleaveLower(d, s2, s3), odd23 = hn::InterleaveUpper(d, s2, s3);
    return {hn::ConcatLowerLower(d, even23, even01), hn::ConcatLowerLower(d, odd23, odd01),
            hn::ConcatUpperUpper(d, even23, even01), hn::ConcatUpperUpper(d, odd23, odd01)};
  } else if constexpr (max_lanes == 2) {
    const V first_low = hn::LoadU(d, base + 4 * b[0]), first_high = hn::LoadU(d, base + 4 * b[0] + 2);
    const V second_low = hn::LoadU(d, base + 4 * b[1]), second_high = hn::LoadU(d, base + 4 * b[1] + 2);
    return {hn::InterleaveLower(d, first_low, second_low), hn::InterleaveUpper(d, first_low, second_low),
            hn::InterleaveLower(d, first_high, second_high), hn::InterleaveUpper(d, first_high, second_high)};
  } else {
    const hn::Vec<DI> offset = hn::ShiftLeft<2>(b_lanes);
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

// The density-diffusion terms of density_diffusion.hpp on lanes.
inline V diffusion_rate(D d, const MolteniColagrossiDiffusion& diffusion, V r_dot_grad, V inverse_r2_eta2, V rho_a,
                        V rho_b, V volume_b) {
  return hn::Set(d, -diffusion.delta_h_c0) * volume_b * hn::Set(d, 2.0) * (rho_b - rho_a) * r_dot_grad *
         inverse_r2_eta2;
}
template <int Dim>
V diffusion_rate(D d, const FourtakasDiffusion& diffusion, const std::array<V, Dim>& r, V r_dot_grad, V inverse_r2_eta2,
                 V rho_a, V rho_b, V volume_b) {
  V g_dot_r_ba = hn::Zero(d);
  for (int k = 0; k < Dim; ++k)
    g_dot_r_ba = g_dot_r_ba - hn::Set(d, diffusion.gravity[static_cast<std::size_t>(k)]) * r[k];
  const V x = hn::Set(d, diffusion.reference_density_over_b) * g_dot_r_ba;
  const V hydrostatic = hn::Set(d, diffusion.reference_density * diffusion.inverse_gamma) * x *
                        (hn::Set(d, 1.0) + hn::Set(d, 0.5 * (diffusion.inverse_gamma - 1.0)) * x);
  return diffusion_rate(d, diffusion.plain, r_dot_grad, inverse_r2_eta2, rho_a, rho_b - hydrostatic, volume_b);
}
template <int Dim>
V diffusion_rate(D d, const MolteniColagrossiDiffusion& diffusion, const std::array<V, Dim>&, V r_dot_grad,
                 V inverse_r2_eta2, V rho_a, V rho_b, V volume_b) {
  return diffusion_rate(d, diffusion, r_dot_grad, inverse_r2_eta2, rho_a, rho_b, volume_b);
}

// What the viscous terms of one block of pairs see.
template <int Dim>
struct ViscousPairs {
  const std::array<V, Dim>& r;
  const std::array<V, Dim>& v;     // v_a - v_b with the viscous velocity of b
  const std::array<V, Dim>& grad;  // grad_a W_ab as the viscous terms see it (Bonet-Lok corrected when on)
  V inverse_r2_eta2, rho_a, rho_b, inverse_rho_b, mass_b, sound_speed_b;
  const RatesInput<Dim>& in;  // a's own fields and b's stresses and eddy viscosities
  std::size_t a;
  const std::int64_t* b;  // the lanes' neighbours, in memory
  hn::Vec<DI> b_lanes;    // and in a vector
};

// The models with a stress or an eddy viscosity per particle, from a pass before the pair pass:
// their pair passes are compiled in a translation unit of their own (vector_rates_stress.cpp).
template <class Viscosity>
constexpr bool stress_family =
    std::is_same_v<Viscosity, LaminarSpsViscosity> || std::is_same_v<Viscosity, StressViscosity> ||
    std::is_same_v<Viscosity, CentralSpsViscosity>;

// The viscous accelerations of rates.hpp's viscous_acceleration, added to `acceleration`.
template <int Dim>
HWY_INLINE void add_viscous(D d, const ArtificialViscosity& model, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  const V v_dot_r = dot<Dim>(p.v, p.r);
  const V mu = hn::Set(d, model.smoothing_length) * v_dot_r * p.inverse_r2_eta2;
  const V c_mean = hn::Set(d, 0.5) * (hn::Set(d, p.in.sound_speed[p.a]) + p.sound_speed_b);
  const V rho_mean = hn::Set(d, 0.5) * (p.rho_a + p.rho_b);
  const V Pi = hn::Set(d, -model.alpha) * c_mean * mu / rho_mean;
  const V factor = hn::IfThenElseZero(v_dot_r < hn::Zero(d), hn::Neg(p.mass_b) * Pi);
  for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(factor, p.grad[k], acceleration[k]);
}
template <int Dim>
HWY_INLINE void add_viscous(D d, const LaminarViscosity& model, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  const V factor =
      hn::Set(d, 4.0 * model.kinematic_viscosity) * dot<Dim>(p.r, p.grad) * p.inverse_r2_eta2 / (p.rho_a + p.rho_b);
  const V scaled = p.mass_b * factor;
  for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(scaled, p.v[k], acceleration[k]);
}
// CentralViscosity::acceleration with nu_ab per lane.
template <int Dim>
HWY_INLINE void add_central(D d, V pair_viscosity, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  constexpr double xi = 2.0 * (Dim + 2);
  const V factor = hn::Set(d, 2.0 * xi) * pair_viscosity * dot<Dim>(p.v, p.r) * p.inverse_r2_eta2 / (p.rho_a + p.rho_b);
  const V scaled = p.mass_b * factor;
  for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(scaled, p.grad[k], acceleration[k]);
}
template <int Dim>
HWY_INLINE void add_viscous(D d, const CentralViscosity& model, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  add_central<Dim>(d, hn::Set(d, model.kinematic_viscosity), p, acceleration);
}

// The entries of the Mat<Dim> b (one per lane) of `matrices`, in Eigen's (column-major) order.
template <int Dim>
std::array<V, Dim * Dim> load_matrices(D d, std::span<const Mat<Dim>> matrices, const std::int64_t* b,
                                       hn::Vec<DI> b_lanes) {
  if constexpr (Dim == 2) {
    static_assert(sizeof(Mat<2>) == sizeof(Record));
    return load_records(d, reinterpret_cast<const Record*>(matrices.data()), b, b_lanes);
  } else {
    const auto* base = matrices.data()->data();
    const hn::Vec<DI> offset = hn::ShiftLeft<3>(b_lanes) + b_lanes;  // 9 b
    std::array<V, Dim * Dim> out;
    for (int e = 0; e < Dim * Dim; ++e) out[static_cast<std::size_t>(e)] = hn::GatherIndex(d, base + e, offset);
    return out;
  }
}

// sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab, with tau/rho in in.sps_stress.
template <int Dim>
HWY_INLINE void add_stress(D d, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  const std::array<V, Dim* Dim> stress_b = load_matrices<Dim>(d, p.in.sps_stress, p.b, p.b_lanes);
  const Mat<Dim> stress_a = p.in.sps_stress[p.a] / p.in.density[p.a];
  for (int k = 0; k < Dim; ++k) {
    V sum = hn::Zero(d);
    for (int j = 0; j < Dim; ++j) {
      const V stress = stress_b[static_cast<std::size_t>(k + j * Dim)] * p.inverse_rho_b + hn::Set(d, stress_a(k, j));
      sum = hn::MulAdd(stress, p.grad[j], sum);
    }
    acceleration[k] = hn::MulAdd(p.mass_b, sum, acceleration[k]);
  }
}
template <int Dim>
HWY_INLINE void add_viscous(D d, const LaminarSpsViscosity& model, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  add_viscous<Dim>(d, model.laminar, p, acceleration);
  add_stress<Dim>(d, p, acceleration);
}
template <int Dim>
HWY_INLINE void add_viscous(D d, const StressViscosity&, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  add_stress<Dim>(d, p, acceleration);
}
// nu0 + the pair's mean eddy viscosity, and the isotropic SPS stress as a pressure.
template <int Dim>
HWY_INLINE void add_viscous(D d, const CentralSpsViscosity& model, const ViscousPairs<Dim>& p, std::array<V, Dim>& acceleration) {
  const V eddy_b = hn::GatherIndex(d, p.in.eddy_viscosity.data(), p.b_lanes);
  const V pair_viscosity =
      hn::Set(d, model.laminar.kinematic_viscosity) + hn::Set(d, 0.5) * (hn::Set(d, p.in.eddy_viscosity[p.a]) + eddy_b);
  add_central<Dim>(d, pair_viscosity, p, acceleration);
  const V isotropic = hn::Set(d, p.in.sps_isotropic[p.a] / p.in.density[p.a]) +
                      hn::GatherIndex(d, p.in.sps_isotropic.data(), p.b_lanes) * p.inverse_rho_b;
  const V factor = hn::Neg(p.mass_b * isotropic);
  for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(factor, p.grad[k], acceleration[k]);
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

// The pairs of one particle inside the support, packed by the first sweep: r_ab by component,
// |r_ab|^2, b, and (where needed) whether b is fluid. Each holds room for one more vector,
// which pads the last block with pairs that add nothing (r = 0, b = a).
template <int Dim>
struct KeptPairs {
  std::array<std::vector<double>, Dim> r;
  std::vector<double> r2, fluid_b;
  std::vector<std::int64_t> index;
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
template <int Dim, class Space>
void keep_pairs_inside(D d, const Space& space, const NeighbourList<Dim>& neighbours, std::span<const Record> places,
                       double support2, std::size_t a, bool need_fluid_b, KeptPairs<Dim>& kept) {
  const DI di;
  const D32 d32;
  const std::size_t lanes = hn::Lanes(d);
  const std::span<const std::uint32_t> list = neighbours.of(a);
  const bool fluid_a = places[a][fluid_flag] > 0.0;
  kept.reserve(list.size() + lanes);
  std::array<V, Dim> x_a;
  for (int k = 0; k < Dim; ++k) x_a[k] = hn::Set(d, places[a][static_cast<std::size_t>(k)]);
  std::size_t count = 0;
  alignas(64) std::array<std::int32_t, max_lanes> padded;
  const PackingTable& packing = PackingTable::instance();
  // The stores below go through these locals, so the compiler need not reload the vectors' data.
  std::array<double*, Dim> r_out;
  for (int k = 0; k < Dim; ++k) r_out[k] = kept.r[k].data();
  double* const r2_out = kept.r2.data();
  double* const fluid_out = kept.fluid_b.data();
  std::int64_t* const index_out = kept.index.data();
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
    if (need_fluid_b) hn::StoreU(hn::TableLookupLanes(place_b[fluid_flag], permutation), d, fluid_out + count);
    for (int k = 0; k < Dim; ++k) hn::StoreU(hn::TableLookupLanes(r[k], permutation), d, r_out[k] + count);
    hn::StoreU(hn::TableLookupLanes(r2, permutation), d, r2_out + count);
    hn::StoreU(hn::BitCast(di, hn::TableLookupLanes(hn::BitCast(d, b), permutation)), di, index_out + count);
    count += static_cast<std::size_t>(__builtin_popcount(bits));
  }
  for (std::size_t lane = 0; lane < lanes; ++lane) {
    for (auto& component : kept.r) component[count + lane] = 0.0;
    kept.r2[count + lane] = 0.0;
    kept.fluid_b[count + lane] = 0.0;
    kept.index[count + lane] = static_cast<std::int64_t>(a);
  }
  kept.count = count;
}

// continuity_and_momentum (Momentum) or continuity of rates.hpp, on lanes of kept pairs.
template <int Dim, bool Momentum, class Correction, class Kernel, class Viscosity, class Space, class Diffusion>
void pair_pass(const Kernel& kernel, const Viscosity& viscosity, const Space& space, const Diffusion& diffusion,
               const NeighbourList<Dim>& neighbours, const RatesInput<Dim>& in, const Vec<Dim>& gravity,
               std::span<double> density_rate, std::span<Vec<Dim>> acceleration_out, std::span<double> viscous_signal) {
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double h = kernel.h;
  const double eta2 = 0.01 * h * h;
  const auto n = static_cast<std::int64_t>(in.position.size());
  if (n == 0) return;
  const double* v = in.velocity.data()->data();
  const double* viscous_v = in.viscous_velocity.data()->data();
  const bool viscous_is_velocity = viscous_v == v;
  // The calling thread's buffer, kept between passes (no allocation per pass); the threads of
  // the region below see it through the span, not through their own thread_local copies.
  thread_local std::vector<Record> buffer;
  buffer.resize(2 * in.position.size());
  const std::span<Record> places(buffer.data(), in.position.size());
  const std::span<Record> scalars(buffer.data() + in.position.size(), in.position.size());
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      Record place{};
      for (int k = 0; k < Dim; ++k) place[static_cast<std::size_t>(k)] = in.position[i][k];
      place[fluid_flag] = in.kind[i] == Kind::fluid ? 1.0 : 0.0;
      places[i] = place;
      scalars[i] = {in.density[i], in.pressure[i], in.mass[i], in.sound_speed[i]};
    }
    KeptPairs<Dim> kept;
#pragma omp for schedule(static)
    for (std::int64_t signed_a = 0; signed_a < n; ++signed_a) {
      const auto a = static_cast<std::size_t>(signed_a);
      const bool fluid_a = in.kind[a] == Kind::fluid;
      const bool wall_a = in.kind[a] == Kind::wall;
      const bool diffuse = Diffusion::enabled && fluid_a && (!Momentum || !wall_a);
      keep_pairs_inside<Dim>(d, space, neighbours, places, support2, a, diffuse, kept);
      std::array<V, Dim> v_a, viscous_v_a, acceleration;
      for (int k = 0; k < Dim; ++k) {
        v_a[k] = hn::Set(d, v[a * Dim + static_cast<std::size_t>(k)]);
        viscous_v_a[k] = v_a[k];
        acceleration[k] = hn::Zero(d);
      }
      const double rho_a_scalar = in.density[a];
      const V rho_a = hn::Set(d, rho_a_scalar);
      const V p_over_rho2_a = hn::Set(d, in.pressure[a] / (rho_a_scalar * rho_a_scalar));
      std::array<V, Dim * Dim> correction_a;  // L_a, column-major (L = I off the fluid)
      if constexpr (Correction::viscous)
        for (int e = 0; e < Dim * Dim; ++e)
          correction_a[static_cast<std::size_t>(e)] = hn::Set(d, in.correction[a].data()[e]);
      V rate = hn::Zero(d), signal = hn::Zero(d);
      std::array<const double*, Dim> kept_r;
      for (int k = 0; k < Dim; ++k) kept_r[k] = kept.r[k].data();
      const double* const kept_r2 = kept.r2.data();
      const double* const kept_fluid_b = kept.fluid_b.data();
      const std::int64_t* const kept_index = kept.index.data();
      for (std::size_t first = 0; first < kept.count; first += lanes) {
        std::array<V, Dim> r, grad, v_ab;
        for (int k = 0; k < Dim; ++k) r[k] = hn::LoadU(d, kept_r[k] + first);
        const V r2 = hn::LoadU(d, kept_r2 + first);
        const hn::Vec<DI> b = hn::LoadU(di, kept_index + first);
        const hn::Vec<DI> offset = component_offset<Dim>(b);
        const V factor = gradient_factor(d, kernel, hn::Sqrt(r2));
        load_vectors<Dim>(d, v, kept_index + first, offset, v_ab);
        for (int k = 0; k < Dim; ++k) {
          grad[k] = factor * r[k];
          v_ab[k] = v_a[k] - v_ab[k];
        }
        const std::array<V, 4> scalars_b = load_records(d, scalars.data(), kept_index + first, b);
        const V mass_b = scalars_b[mass];
        rate = hn::MulAdd(mass_b, dot<Dim>(v_ab, grad), rate);  // eq. (6)
        const bool forces = Momentum && !wall_a;
        if (!forces && !diffuse) continue;
        const V rho_b = scalars_b[density];
        const V inverse_rho_b = hn::Set(d, 1.0) / rho_b;
        const V inverse_r2_eta2 = hn::Set(d, 1.0) / (r2 + hn::Set(d, eta2));
        const V r_dot_grad = dot<Dim>(r, grad);
        if constexpr (Diffusion::enabled)
          if (diffuse) {
            const V fluid_b = hn::LoadU(d, kept_fluid_b + first);
            const V term =
                diffusion_rate<Dim>(d, diffusion, r, r_dot_grad, inverse_r2_eta2, rho_a, rho_b, mass_b * inverse_rho_b);
            rate = rate + hn::IfThenElseZero(fluid_b > hn::Zero(d), term);
          }
        if constexpr (Momentum) {
          if (!forces) continue;
          const V p_over_rho2_b = scalars_b[pressure] * (inverse_rho_b * inverse_rho_b);
          std::array<V, Dim> grad_corrected = grad;
          if constexpr (Correction::viscous)
            for (int k = 0; k < Dim; ++k) {
              V sum = hn::Zero(d);
              for (int j = 0; j < Dim; ++j)
                sum = hn::MulAdd(correction_a[static_cast<std::size_t>(k + j * Dim)], grad[j], sum);
              grad_corrected[k] = sum;
            }
          const std::array<V, Dim>& grad_pressure = Correction::pressure ? grad_corrected : grad;
          const V pressure = hn::Neg(mass_b * (p_over_rho2_a + p_over_rho2_b));  // eq. (5)
          for (int k = 0; k < Dim; ++k) acceleration[k] = hn::MulAdd(pressure, grad_pressure[k], acceleration[k]);
          std::array<V, Dim> viscous_v_ab = v_ab;
          if (!viscous_is_velocity) {
            load_vectors<Dim>(d, viscous_v, kept_index + first, offset, viscous_v_ab);
            for (int k = 0; k < Dim; ++k) viscous_v_ab[k] = viscous_v_a[k] - viscous_v_ab[k];
          }
          add_viscous<Dim>(
              d, viscosity,
              ViscousPairs<Dim>{r, viscous_v_ab, grad_corrected, inverse_r2_eta2, rho_a, rho_b, inverse_rho_b, mass_b,
                                scalars_b[sound_speed], in, a, kept_index + first, b},
              acceleration);
          signal = hn::Max(signal, hn::Abs(hn::Set(d, h) * dot<Dim>(v_ab, r) * inverse_r2_eta2));
        }
      }
      density_rate[a] = hn::GetLane(hn::SumOfLanes(d, rate));
      if constexpr (Momentum) {
        Vec<Dim> sum;
        for (int k = 0; k < Dim; ++k) sum[k] = hn::GetLane(hn::SumOfLanes(d, acceleration[k]));
        acceleration_out[a] = fluid_a ? Vec<Dim>(sum + gravity) : wall_a ? Vec<Dim>::Zero() : sum;
        viscous_signal[a] = hn::GetLane(hn::MaxOfLanes(d, signal));
      }
    }
  }
}

// The momentum pair pass for the options in args, among the (viscosity, correction) pairs the
// scalar pass is compiled for whose family is Stress (the other family compiles nothing).
template <int Dim, bool Stress>
void pair_pass_of_family(const PairPassArguments<Dim>& args, const Vec<Dim>& gravity, const RatesOutput<Dim>& out) {
  std::visit(
      [&](const auto& kernel, const auto& viscosity, const auto& correction, const auto& space, const auto& diffusion) {
        using Viscosity = std::decay_t<decltype(viscosity)>;
        using Correction = std::decay_t<decltype(correction)>;
        if constexpr (generic_pair_pass<Viscosity, Correction>() && stress_family<Viscosity> == Stress)
          pair_pass<Dim, true, Correction>(kernel, viscosity, space, diffusion, args.neighbours, args.in, gravity,
                                           out.density_rate, out.acceleration, out.viscous_signal);
      },
      args.kernel, args.viscosity, args.correction, args.space, args.diffusion);
}

#endif  // IMPULSE_VECTOR_LANES

}  // namespace impulse::fluid::vector::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle
