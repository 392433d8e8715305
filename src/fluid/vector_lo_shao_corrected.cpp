// The fused pass of the corrected Lo & Shao model (fluid/lo_shao_corrected.hpp) on SIMD lanes:
// the same sums, one pair per lane, on the pair passes' packing sweep and records
// (vector_pair_pass-inl.hpp); the lanes' sums are added into LoShaoCorrectedSums and finished by
// the scalar pass's own code (L_a, its fallback, the contraction). Highway compiles this file
// once per instruction set (foreach_target.h includes it again for each); HWY_ONCE holds what is
// built once.
#include "impulse/fluid/vector_rates.hpp"
#include "src/fluid/vector_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/fluid/vector_lo_shao_corrected.cpp"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include <array>
#include <variant>

#include "impulse/fluid/lo_shao_corrected.hpp"
#include "src/fluid/vector_pair_pass-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace impulse::fluid::vector::HWY_NAMESPACE {

#if IMPULSE_VECTOR_LANES

template <int Dim, class Correction, class Kernel, class Space, class Diffusion>
std::int64_t lo_shao_corrected(const Kernel& kernel, const LaminarViscosity& viscosity, const Space& space,
                               const Diffusion& diffusion, const NeighbourList<Dim>& neighbours,
                               const RatesInput<Dim>& in, const Vec<Dim>& gravity, double min_reciprocal_condition,
                               std::span<Mat<Dim>> correction, const RatesOutput<Dim>& out) {
  constexpr int cross_count = LoShaoCorrectedSums<Dim>::cross_count;
  static constexpr auto axis_pair = axis_pairs<Dim>();
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const double h = kernel.h;
  const double eta2 = 0.01 * h * h;
  const auto n = static_cast<std::int64_t>(in.position.size());
  if (n == 0) return 0;
  const double* v = in.velocity.data()->data();
  const double* viscous_v = in.viscous_velocity.data()->data();
  const bool viscous_is_velocity = viscous_v == v;
  const NeighbourFields<Dim, double> fields =
      NeighbourFields<Dim, double>::make(in.position.size(), viscous_is_velocity);
  std::int64_t fallbacks = 0;
#pragma omp parallel reduction(+ : fallbacks)
  {
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) fields.fill(static_cast<std::size_t>(i), in);
    KeptPairs<Dim, double> kept;
#pragma omp for schedule(static)
    for (std::int64_t signed_a = 0; signed_a < n; ++signed_a) {
      const auto a = static_cast<std::size_t>(signed_a);
      const bool fluid_a = in.kind[a] == Kind::fluid;
      const bool wall_a = in.kind[a] == Kind::wall;
      const bool diffuse = Diffusion::enabled && fluid_a;
      keep_pairs_inside<Dim>(d, space, neighbours, fields.places, support2, a, diffuse, kept);
      std::array<V, Dim> v_a, pressure_sum, M_squares;
      std::array<V, cross_count> M_crosses;
      std::array<V, Dim * Dim> T_squares;          // (k, i): sum_b w_ab (v_ab)_i (r_ab)_k^2, as Sums
      std::array<V, Dim * cross_count> T_crosses;  // (i, jk), column-major as Sums
      for (int k = 0; k < Dim; ++k) {
        v_a[k] = hn::Set(d, v[a * Dim + static_cast<std::size_t>(k)]);
        pressure_sum[k] = M_squares[k] = hn::Zero(d);
      }
      for (auto& e : M_crosses) e = hn::Zero(d);
      for (auto& e : T_squares) e = hn::Zero(d);
      for (auto& e : T_crosses) e = hn::Zero(d);
      const double rho_a_scalar = in.density[a];
      const V rho_a = hn::Set(d, rho_a_scalar);
      const V p_over_rho2_a = hn::Set(d, in.pressure[a] / (rho_a_scalar * rho_a_scalar));
      const V four_nu = hn::Set(d, 4.0 * viscosity.kinematic_viscosity);
      V rate = hn::Zero(d), signal = hn::Zero(d);
      for (std::size_t first = 0; first < kept.count; first += lanes) {
        std::array<V, Dim> r, grad, v_ab;
        for (int k = 0; k < Dim; ++k) r[k] = hn::LoadU(d, kept.r[k].data() + first);
        const V r2 = hn::LoadU(d, kept.r2.data() + first);
        const std::int64_t* b_in_memory = kept.index.data() + first;
        const auto b = hn::LoadU(di, b_in_memory);
        const V factor = gradient_factor(d, kernel, hn::Sqrt(r2));
        velocity_difference<Dim>(d, v_a, v, fields.velocities, b_in_memory, b, v_ab);
        for (int k = 0; k < Dim; ++k) grad[k] = factor * r[k];
        const std::array<V, 4> scalars_b = load_records(d, fields.scalars.data(), b_in_memory, b);
        const V mass_b = scalars_b[mass];
        rate = hn::MulAdd(mass_b, dot<Dim>(v_ab, grad), rate);  // eq. (6), uncorrected
        if (wall_a) continue;
        const V rho_b = scalars_b[density];
        const V inverse_rho_b = hn::Set(d, 1.0) / rho_b;
        const V volume_b = mass_b * inverse_rho_b;
        const V inverse_r2_eta2 = hn::Set(d, 1.0) / (r2 + hn::Set(d, eta2));
        if constexpr (Diffusion::enabled)
          if (diffuse) {
            const V fluid_b = hn::LoadU(d, kept.fluid_b.data() + first);
            const V term =
                diffusion_rate<D, Dim>(d, diffusion, r, dot<Dim>(r, grad), inverse_r2_eta2, rho_a, rho_b, volume_b);
            rate = rate + hn::IfThenElseZero(fluid_b > hn::Zero(d), term);
          }
        const V pressure_factor =
            hn::Neg(mass_b * (p_over_rho2_a + scalars_b[pressure] * (inverse_rho_b * inverse_rho_b)));  // eq. (5)
        for (int k = 0; k < Dim; ++k) pressure_sum[k] = hn::MulAdd(pressure_factor, grad[k], pressure_sum[k]);
        std::array<V, Dim> squares, viscous_v_ab = v_ab;
        std::array<V, cross_count> crosses;
        for (int k = 0; k < Dim; ++k) squares[k] = r[k] * r[k];
        // A loop over a constant table, not for_each_axis_pair: a lambda compiled for this
        // instruction set is not inlined into a function compiled without it.
        for (int jk = 0; jk < cross_count; ++jk) crosses[jk] = r[axis_pair[jk][0]] * r[axis_pair[jk][1]];
        const V volume_F = volume_b * factor;
        for (int k = 0; k < Dim; ++k) M_squares[k] = hn::NegMulAdd(volume_F, squares[k], M_squares[k]);
        for (int jk = 0; jk < cross_count; ++jk) M_crosses[jk] = hn::NegMulAdd(volume_F, crosses[jk], M_crosses[jk]);
        if (!viscous_is_velocity)
          velocity_difference<Dim>(d, v_a, viscous_v, fields.viscous_velocities, b_in_memory, b, viscous_v_ab);
        const V w = mass_b * four_nu * inverse_r2_eta2 / (rho_a + rho_b) * factor;
        for (int i = 0; i < Dim; ++i) {
          const V w_v = w * viscous_v_ab[i];
          for (int k = 0; k < Dim; ++k) T_squares[k + i * Dim] = hn::MulAdd(squares[k], w_v, T_squares[k + i * Dim]);
          for (int jk = 0; jk < cross_count; ++jk)
            T_crosses[i + jk * Dim] = hn::MulAdd(w_v, crosses[jk], T_crosses[i + jk * Dim]);
        }
        signal = hn::Max(signal, hn::Abs(hn::Set(d, h) * dot<Dim>(v_ab, r) * inverse_r2_eta2));
      }
      const auto sum = [&](V lanes_of) { return hn::GetLane(hn::SumOfLanes(d, lanes_of)); };
      LoShaoCorrectedSums<Dim> s;
      s.density_rate = sum(rate);
      s.signal = hn::GetLane(hn::MaxOfLanes(d, signal));
      for (int k = 0; k < Dim; ++k) {
        (Correction::pressure ? s.pressure_raw : s.acceleration)[k] = sum(pressure_sum[k]);
        s.M_squares[k] = sum(M_squares[k]);
      }
      for (int jk = 0; jk < cross_count; ++jk) s.M_crosses[jk] = sum(M_crosses[jk]);
      for (int e = 0; e < Dim * Dim; ++e) s.T_squares.data()[e] = sum(T_squares[e]);
      for (int e = 0; e < Dim * cross_count; ++e) s.T_crosses.data()[e] = sum(T_crosses[e]);
      fallbacks +=
          !finish_lo_shao_corrected<Dim, Correction>(s, in.kind[a], gravity, min_reciprocal_condition, correction[a],
                                                     out.density_rate[a], out.acceleration[a], out.viscous_signal[a]);
    }
  }
  return fallbacks;
}

template <int Dim>
std::int64_t corrected_of(const PairPassArguments<Dim>& args, const Vec<Dim>& gravity, double min_reciprocal_condition,
                          std::span<Mat<Dim>> correction, const RatesOutput<Dim>& out) {
  const auto& lo_shao = std::get<LaminarViscosity>(args.viscosity);
  return std::visit(
      [&](const auto& kernel, const auto& corrected, const auto& space, const auto& diffusion) -> std::int64_t {
        using Correction = std::decay_t<decltype(corrected)>;
        if constexpr (Correction::viscous)
          return lo_shao_corrected<Dim, Correction>(kernel, lo_shao, space, diffusion, args.neighbours, args.in,
                                                    gravity, min_reciprocal_condition, correction, out);
        return 0;
      },
      args.kernel, args.correction, args.space, args.diffusion);
}

#else

template <int Dim>
std::int64_t corrected_of(const PairPassArguments<Dim>&, const Vec<Dim>&, double, std::span<Mat<Dim>>,
                          const RatesOutput<Dim>&) {
  return 0;
}

#endif

std::int64_t LoShaoCorrected2(const PairPassArguments<2>& args, const Vec<2>& gravity, double min_reciprocal_condition,
                              std::span<Mat<2>> correction, const RatesOutput<2>& out) {
  return corrected_of<2>(args, gravity, min_reciprocal_condition, correction, out);
}
std::int64_t LoShaoCorrected3(const PairPassArguments<3>& args, const Vec<3>& gravity, double min_reciprocal_condition,
                              std::span<Mat<3>> correction, const RatesOutput<3>& out) {
  return corrected_of<3>(args, gravity, min_reciprocal_condition, correction, out);
}

}  // namespace impulse::fluid::vector::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace impulse::fluid::vector {

HWY_EXPORT(LoShaoCorrected2);
HWY_EXPORT(LoShaoCorrected3);

std::int64_t lo_shao_corrected_rates(const PairPassArguments<2>& args, const Vec<2>& gravity,
                                     double min_reciprocal_condition, std::span<Mat<2>> correction,
                                     const RatesOutput<2>& out) {
  return HWY_DYNAMIC_DISPATCH(LoShaoCorrected2)(args, gravity, min_reciprocal_condition, correction, out);
}
std::int64_t lo_shao_corrected_rates(const PairPassArguments<3>& args, const Vec<3>& gravity,
                                     double min_reciprocal_condition, std::span<Mat<3>> correction,
                                     const RatesOutput<3>& out) {
  return HWY_DYNAMIC_DISPATCH(LoShaoCorrected3)(args, gravity, min_reciprocal_condition, correction, out);
}

}  // namespace impulse::fluid::vector
#endif
