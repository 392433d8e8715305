// The velocity gradient and the Bonet-Lok matrices on SIMD lanes (fluid/vector_gradients.hpp).
// Highway compiles this file once per instruction set (foreach_target.h includes it again for
// each); HWY_ONCE holds what is built once.
#include "impulse/fluid/vector_gradients.hpp"

#include "src/fluid/vector_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/fluid/vector_gradients.cpp"
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include <array>
#include <variant>
#include <vector>

#include "impulse/fluid/bonet_lok.hpp"
#include "src/fluid/vector_pair_pass-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace impulse::fluid::vector::HWY_NAMESPACE {

using Sums = detail::GradientSums;

#if IMPULSE_VECTOR_LANES

// A neighbour's record: its velocity (a zero after it in 2D) and its volume.
enum MotionField : std::size_t { volume = 3 };

// For every fluid particle a, over its pairs inside the support (r_ab = x_a - x_b, grad_a W_ab =
// F(r) r_ab, V_b = m_b / rho_b):
//   M_a = -sum_b V_b grad_a W_ab (x) r_ab,   G_a = sum_b (v_b - v_a) (x) V_b grad_a W_ab,
// then L_a = M_a^-1 (or I, as invert_or_fall_back decides) and G_a L_a^T where both are summed.
// Off the fluid L_a = I and G_a = 0, as in the scalar passes.
template <int Dim, Sums sums, class Kernel, class Space>
std::int64_t gradient_sums(const Kernel& kernel, const Space& space, const GradientArguments<Dim>& args,
                           double min_reciprocal_condition, std::span<Mat<Dim>> correction,
                           std::span<Mat<Dim>> gradient) {
  constexpr bool with_matrices = sums != Sums::gradient, with_gradient = sums != Sums::matrices;
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const auto n = static_cast<std::int64_t>(args.position.size());
  thread_local std::vector<Record> place_buffer, motion_buffer;
  place_buffer.resize(args.position.size());
  motion_buffer.resize(args.position.size());
  const std::span<Record> places = place_buffer, motions = motion_buffer;
  std::int64_t fallbacks = 0;
#pragma omp parallel reduction(+ : fallbacks)
  {
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      Record motion{};
      for (int k = 0; k < Dim; ++k) motion[static_cast<std::size_t>(k)] = args.velocity[i][k];
      motion[volume] = args.mass[i] / args.density[i];
      places[i] = place_of<Dim>(args.position[i], args.kind[i]);
      motions[i] = motion;
    }
    KeptPairs<Dim, double> kept;
#pragma omp for schedule(static)
    for (std::int64_t signed_a = 0; signed_a < n; ++signed_a) {
      const auto a = static_cast<std::size_t>(signed_a);
      if constexpr (with_matrices) correction[a].setIdentity();
      if constexpr (with_gradient) gradient[a].setZero();
      if (args.kind[a] != Kind::fluid) continue;
      keep_pairs_inside<Dim>(d, space, args.neighbours, places, support2, a, false, kept);
      std::array<V, Dim> v_a;
      for (int k = 0; k < Dim; ++k) v_a[k] = hn::Set(d, args.velocity[a][k]);
      std::array<V, Dim * Dim> m_sum, g_sum;  // column-major, as Mat
      for (auto& e : m_sum) e = hn::Zero(d);
      for (auto& e : g_sum) e = hn::Zero(d);
      for (std::size_t first = 0; first < kept.count; first += lanes) {
        std::array<V, Dim> r, weighted_grad;
        for (int k = 0; k < Dim; ++k) r[k] = hn::LoadU(d, kept.r[k].data() + first);
        const V factor = gradient_factor(d, kernel, hn::Sqrt(hn::LoadU(d, kept.r2.data() + first)));
        const std::int64_t* b = kept.index.data() + first;
        const std::array<V, 4> motion_b = load_records(d, motions.data(), b, hn::LoadU(di, b));
        for (int k = 0; k < Dim; ++k) weighted_grad[k] = motion_b[volume] * (factor * r[k]);
        for (int j = 0; j < Dim; ++j)
          for (int i = 0; i < Dim; ++i) {
            const auto e = static_cast<std::size_t>(i + j * Dim);
            if constexpr (with_matrices) m_sum[e] = hn::NegMulAdd(weighted_grad[i], r[j], m_sum[e]);
            if constexpr (with_gradient)
              g_sum[e] = hn::MulAdd(motion_b[static_cast<std::size_t>(i)] - v_a[i], weighted_grad[j], g_sum[e]);
          }
      }
      Mat<Dim> M, G;
      for (int e = 0; e < Dim * Dim; ++e) {
        const auto k = static_cast<std::size_t>(e);
        if constexpr (with_matrices) M.data()[e] = hn::GetLane(hn::SumOfLanes(d, m_sum[k]));
        if constexpr (with_gradient) G.data()[e] = hn::GetLane(hn::SumOfLanes(d, g_sum[k]));
      }
      if constexpr (with_matrices) fallbacks += !invert_or_fall_back<Dim>(M, min_reciprocal_condition, correction[a]);
      if constexpr (sums == Sums::both)
        gradient[a] = G * correction[a].transpose();
      else if constexpr (with_gradient)
        gradient[a] = G;
    }
  }
  return fallbacks;
}

template <int Dim>
std::int64_t sums_of(const GradientArguments<Dim>& args, Sums sums, double min_reciprocal_condition,
                     std::span<Mat<Dim>> correction, std::span<Mat<Dim>> gradient) {
  return std::visit(
      [&](const auto& kernel, const auto& space) -> std::int64_t {
        switch (sums) {
          case Sums::gradient:
            return gradient_sums<Dim, Sums::gradient>(kernel, space, args, min_reciprocal_condition, correction,
                                                      gradient);
          case Sums::matrices:
            return gradient_sums<Dim, Sums::matrices>(kernel, space, args, min_reciprocal_condition, correction,
                                                      gradient);
          case Sums::both:
            break;
        }
        return gradient_sums<Dim, Sums::both>(kernel, space, args, min_reciprocal_condition, correction, gradient);
      },
      args.kernel, args.space);
}

#else

template <int Dim>
std::int64_t sums_of(const GradientArguments<Dim>&, Sums, double, std::span<Mat<Dim>>, std::span<Mat<Dim>>) {
  return 0;
}

#endif

std::int64_t Sums2(const GradientArguments<2>& args, Sums sums, double min_reciprocal_condition,
                   std::span<Mat<2>> correction, std::span<Mat<2>> gradient) {
  return sums_of<2>(args, sums, min_reciprocal_condition, correction, gradient);
}
std::int64_t Sums3(const GradientArguments<3>& args, Sums sums, double min_reciprocal_condition,
                   std::span<Mat<3>> correction, std::span<Mat<3>> gradient) {
  return sums_of<3>(args, sums, min_reciprocal_condition, correction, gradient);
}

}  // namespace impulse::fluid::vector::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace impulse::fluid::vector {

HWY_EXPORT(Sums2);
HWY_EXPORT(Sums3);

using Sums = detail::GradientSums;

void velocity_gradient(const GradientArguments<2>& args, std::span<Mat<2>> gradient) {
  HWY_DYNAMIC_DISPATCH(Sums2)(args, Sums::gradient, 0.0, {}, gradient);
}
void velocity_gradient(const GradientArguments<3>& args, std::span<Mat<3>> gradient) {
  HWY_DYNAMIC_DISPATCH(Sums3)(args, Sums::gradient, 0.0, {}, gradient);
}
std::int64_t corrected_velocity_gradient(const GradientArguments<2>& args, double min_reciprocal_condition,
                                         std::span<Mat<2>> correction, std::span<Mat<2>> gradient) {
  return HWY_DYNAMIC_DISPATCH(Sums2)(args, Sums::both, min_reciprocal_condition, correction, gradient);
}
std::int64_t corrected_velocity_gradient(const GradientArguments<3>& args, double min_reciprocal_condition,
                                         std::span<Mat<3>> correction, std::span<Mat<3>> gradient) {
  return HWY_DYNAMIC_DISPATCH(Sums3)(args, Sums::both, min_reciprocal_condition, correction, gradient);
}
std::int64_t bonet_lok_matrices(const GradientArguments<2>& args, double min_reciprocal_condition,
                                std::span<Mat<2>> correction) {
  return HWY_DYNAMIC_DISPATCH(Sums2)(args, Sums::matrices, min_reciprocal_condition, correction, {});
}
std::int64_t bonet_lok_matrices(const GradientArguments<3>& args, double min_reciprocal_condition,
                                std::span<Mat<3>> correction) {
  return HWY_DYNAMIC_DISPATCH(Sums3)(args, Sums::matrices, min_reciprocal_condition, correction, {});
}

}  // namespace impulse::fluid::vector
#endif
