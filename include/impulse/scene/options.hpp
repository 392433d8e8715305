#pragma once
// The scene keys whose value is one of a fixed set of strings, one table each: the string a scene
// writes, the value it sets and a line saying what it means. The loader reads through these
// tables, `impulse check` prints from them, and tests/unit/options_test.cpp holds the key tables
// of docs/scene-format.md to them.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "impulse/scene/settings.hpp"

namespace impulse::options {

template <class Value>
struct Choice {
  std::string_view key;  // as a scene file writes it
  Value value;
  std::string_view description;  // one line
};

template <class Value, std::size_t N>
struct Option {
  std::string_view section;  // the object holding the key, as docs/scene-format.md titles it; "" at the top level
  std::string_view key;
  Value fallback;  // where the scene does not give the key
  std::array<Choice<Value>, N> choices;

  // The choice written `text`, or nullptr.
  constexpr const Choice<Value>* find(std::string_view text) const {
    for (const auto& c : choices)
      if (c.key == text) return &c;
    return nullptr;
  }

  constexpr const Choice<Value>& choice_of(Value value) const {
    for (const auto& c : choices)
      if (c.value == value) return c;
    throw std::logic_error("options: a value of \"" + std::string(key) + "\" without a key");
  }
  constexpr std::string_view key_of(Value value) const { return choice_of(value).key; }

  // The keys in table order, as the loader's messages list them.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& c : choices) out.emplace_back(c.key);
    return out;
  }
};

// Keys and values each distinct and the fallback among the values: the lookups above are then
// one-to-one, checked when the tables compile.
template <class Value, std::size_t N>
constexpr bool well_formed(const Option<Value, N>& option) {
  bool fallback_listed = false;
  for (std::size_t i = 0; i < N; ++i) {
    if (option.choices[i].key.empty()) return false;
    fallback_listed = fallback_listed || option.choices[i].value == option.fallback;
    for (std::size_t j = 0; j < i; ++j)
      if (option.choices[i].key == option.choices[j].key || option.choices[i].value == option.choices[j].value)
        return false;
  }
  return fallback_listed;
}

// Top level.
inline constexpr Option kernel{
    "", "kernel", KernelType::quadratic,
    std::to_array<Choice<KernelType>>({
        {"quadratic", KernelType::quadratic, "quadratic of Johnson et al. (1996), paper eq. (8)"},
        {"cubic_spline", KernelType::cubic_spline, "cubic B-spline (Monaghan & Lattanzio 1985)"},
        {"wendland_c2", KernelType::wendland_c2, "Wendland C2 (Wendland 1995)"},
    })};

inline constexpr Option boundary_pressure{
    "", "boundary_pressure", boundaries::BoundaryPressure::dynamic,
    std::to_array<Choice<boundaries::BoundaryPressure>>({
        {"dynamic", boundaries::BoundaryPressure::dynamic, "from the continuity equation (Crespo et al. 2007)"},
        {"extrapolated", boundaries::BoundaryPressure::extrapolated,
         "extrapolated from the fluid (Adami, Hu & Adams 2012)"},
    })};

// "viscosity".
inline constexpr Option viscosity_model{
    "viscosity", "model", fluid::ViscosityModel::artificial,
    std::to_array<Choice<fluid::ViscosityModel>>({
        {"artificial", fluid::ViscosityModel::artificial, "artificial viscosity (Monaghan 1992), paper eq. (7)"},
        {"laminar", fluid::ViscosityModel::laminar, "laminar, nu0 times the Laplacian of v"},
        {"laminar_sps", fluid::ViscosityModel::laminar_sps,
         "laminar + sub-particle-scale turbulence (Dalrymple & Rogers 2006)"},
    })};

inline constexpr Option laminar_form{
    "viscosity", "laminar_form", fluid::LaminarForm::lo_shao,
    std::to_array<Choice<fluid::LaminarForm>>({
        {"lo_shao", fluid::LaminarForm::lo_shao, "Lo & Shao (2002), paper eq. (11)"},
        {"stress", fluid::LaminarForm::stress, "the divergence of 2 nu0 S from the velocity gradient"},
        {"central", fluid::LaminarForm::central,
         "a central pair force (Monaghan & Cleary): conserves angular momentum exactly"},
    })};

// The value: whether the viscous terms see wall and body particles at the mirrored velocity.
inline constexpr Option wall_velocity{
    "viscosity", "wall_velocity", false,
    std::to_array<Choice<bool>>({
        {"at_rest", false, "wall and body particles at their own velocity"},
        {"mirrored", true, "the fluid's velocity mirrored through the wall (Adami, Hu & Adams 2012)"},
    })};

inline constexpr Option correction{"viscosity", "correction", fluid::CorrectionMode::none,
                                   std::to_array<Choice<fluid::CorrectionMode>>({
                                       {"none", fluid::CorrectionMode::none, "the plain kernel gradient"},
                                       {"bonet_lok", fluid::CorrectionMode::viscous, "viscous terms"},
                                       {"bonet_lok_all", fluid::CorrectionMode::all, "every gradient"},
                                   })};

// "density_filter".
inline constexpr Option density_filter{"density_filter", "type", DensityFilterType::shepard,
                                       std::to_array<Choice<DensityFilterType>>({
                                           {"shepard", DensityFilterType::shepard, "Shepard filter every N steps"},
                                           {"none", DensityFilterType::none, "no density filter"},
                                       })};

inline constexpr Option density_diffusion_form{
    "density_filter", "delta_sph_form", DensityDiffusionForm::fourtakas,
    std::to_array<Choice<DensityDiffusionForm>>({
        {"fourtakas", DensityDiffusionForm::fourtakas, "beyond the hydrostatic difference (Fourtakas et al. 2019)"},
        {"molteni_colagrossi", DensityDiffusionForm::molteni_colagrossi, "the plain term (Molteni & Colagrossi 2009)"},
    })};

// "time".
inline constexpr Option integrator{
    "time", "integrator", IntegratorType::predictor_corrector,
    std::to_array<Choice<IntegratorType>>({
        {"predictor_corrector", IntegratorType::predictor_corrector,
         "predictor-corrector: two rate evaluations a step"},
        {"verlet", IntegratorType::verlet, "Verlet: one rate evaluation a step"},
        {"kick_drift_kick", IntegratorType::kick_drift_kick, "symplectic kick-drift-kick (Adami et al. 2013)"},
    })};

// "walls", a polyline's. The value: whether the layers lie on the right of its direction.
inline constexpr Option solid_side{"walls", "solid_side", true,
                                   std::to_array<Choice<bool>>({
                                       {"right", true, "layers on the right of the direction of travel"},
                                       {"left", false, "layers on the left of the direction of travel"},
                                   })};

// "bodies", a coupled motion's.
inline constexpr Option constraint{
    "bodies", "constraint", bodies::Constraint::none,
    std::to_array<Choice<bodies::Constraint>>({
        {"none", bodies::Constraint::none, "free in the x-y plane"},
        {"vertical", bodies::Constraint::vertical, "moves along y only"},
        {"horizontal", bodies::Constraint::horizontal, "moves along x only"},
        {"xy_plane", bodies::Constraint::xy_plane, "moves in the x-y plane and turns about z only (3D)"},
    })};

// "output".
inline constexpr Option compression{"output", "compression", Compression::lz4,
                                    std::to_array<Choice<Compression>>({
                                        {"lz4", Compression::lz4, "LZ4-compressed"},
                                        {"zlib", Compression::zlib, "zlib-compressed"},
                                        {"none", Compression::none, "uncompressed"},
                                    })};

// Calls fn(option) for every table above: the checks here and in the tests reach each through it.
template <class Fn>
constexpr void for_each_option(Fn&& fn) {
  fn(kernel);
  fn(boundary_pressure);
  fn(viscosity_model);
  fn(laminar_form);
  fn(wall_velocity);
  fn(correction);
  fn(density_filter);
  fn(density_diffusion_form);
  fn(integrator);
  fn(solid_side);
  fn(constraint);
  fn(compression);
}

static_assert([] {
  bool all = true;
  for_each_option([&](const auto& option) { all = all && well_formed(option); });
  return all;
}());

}  // namespace impulse::options
