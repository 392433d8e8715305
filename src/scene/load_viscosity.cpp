#include "impulse/scene/load_viscosity.hpp"

#include "impulse/scene/options.hpp"
#include "impulse/scene/scene_readers.hpp"

namespace impulse::scene {

template <int Dim>
void read_viscosity(JsonObject& root, Settings<Dim>& s) {
  // The filter width Delta is the particle spacing unless the scene gives another, "viscosity" object or not.
  s.sps.filter_width = s.particle_spacing;
  if (!root.has("viscosity")) return;
  JsonObject v = root.object("viscosity");
  s.viscosity = read_option(v, options::viscosity_model);
  const std::string model(options::viscosity_model.key_of(s.viscosity));
  // Keys that belong to another model are errors too: a setting that does nothing is a trap.
  auto only_for = [&](const std::string& key, bool applies, const std::string& models) {
    if (v.has(key) && !applies) v.fail(key, "applies to the " + models + " model only, not to \"" + model + "\"");
  };
  const bool artificial = s.viscosity == fluid::ViscosityModel::artificial;
  const bool sps = s.viscosity == fluid::ViscosityModel::laminar_sps;
  only_for("alpha", artificial, "\"artificial\"");
  only_for("kinematic_viscosity", !artificial, "\"laminar\" and \"laminar_sps\"");
  only_for("laminar_form", !artificial, "\"laminar\" and \"laminar_sps\"");
  only_for("wall_velocity", !artificial, "\"laminar\" and \"laminar_sps\"");
  s.mirrored_wall_velocity = read_option(v, options::wall_velocity);
  s.laminar_form = read_option(v, options::laminar_form);
  for (const char* key : {"smagorinsky_constant", "blin_constant", "filter_width"})
    only_for(key, sps, "\"laminar_sps\"");
  s.artificial_alpha = v.number("alpha", 0.01);
  if (s.artificial_alpha < 0.0 || s.artificial_alpha > 1.0)
    v.fail("alpha", "expected a number in [0, 1], found " + describe(v.at("alpha")));
  s.kinematic_viscosity = v.positive("kinematic_viscosity", 1e-6);
  s.sps.smagorinsky = v.positive("smagorinsky_constant", 0.12);
  s.sps.blin = v.number("blin_constant", 0.0066);
  if (s.sps.blin < 0.0) v.fail("blin_constant", "expected a number >= 0, found " + describe(v.at("blin_constant")));
  if (v.has("filter_width")) s.sps.filter_width = v.positive("filter_width");

  s.correction = read_option(v, options::correction);
  if (artificial && s.correction == fluid::CorrectionMode::viscous)
    v.fail("correction",
           "\"bonet_lok\" corrects the laminar and SPS viscous terms, which the \"artificial\" model "
           "does not have; use \"bonet_lok_all\" to correct every gradient, or a laminar model");
  if (s.laminar_form == fluid::LaminarForm::central && s.correction != fluid::CorrectionMode::none)
    v.fail("correction",
           "the \"central\" laminar form conserves angular momentum without a correction, and a corrected "
           "gradient would turn its pair force off the line between the particles; use \"none\", or another "
           "\"laminar_form\"");
  if (v.has("isotropic_weights") && s.laminar_form != fluid::LaminarForm::central)
    v.fail("isotropic_weights", "applies to the \"central\" laminar form only (\"laminar_form\": \"central\")");
  s.isotropic_weights = v.boolean("isotropic_weights", false);
  only_for("correction_min_reciprocal_condition", s.correction != fluid::CorrectionMode::none,
           "corrected (\"correction\": \"bonet_lok\" or \"bonet_lok_all\")");
  s.correction_min_reciprocal_condition = v.number("correction_min_reciprocal_condition", 0.1);
  if (s.correction_min_reciprocal_condition < 0.0 || s.correction_min_reciprocal_condition >= 1.0)
    v.fail("correction_min_reciprocal_condition",
           "expected a number in [0, 1), found " + describe(v.at("correction_min_reciprocal_condition")));
  v.finish();
}

template void read_viscosity(JsonObject&, Settings<2>&);
template void read_viscosity(JsonObject&, Settings<3>&);

}  // namespace impulse::scene
