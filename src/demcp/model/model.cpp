// SPDX-License-Identifier: MIT
#include "demcp/model/model.hpp"

#include <cmath>

namespace demcp {

double friction_coefficient(double angle_deg) { return std::tan(angle_deg * M_PI / 180.0); }

HardeningScheme hardening_scheme(const std::string& name) {
  if (name == "self") return HardeningScheme::self;
  if (name == "neighbour") return HardeningScheme::neighbour;
  if (name == "next_nearest") return HardeningScheme::next_nearest;
  if (name == "exponential") return HardeningScheme::exponential;
  return HardeningScheme::none;
}

ManyBodyType manybody_type(const std::string& name) {
  return name == "volumetric"     ? ManyBodyType::volumetric
         : name == "local_strain" ? ManyBodyType::local_strain
                                  : ManyBodyType::none;
}

double bulk_solid_fraction(const std::string& packing_type, double porosity) {
  return packing_type == "fcc"      ? M_PI / (3.0 * std::sqrt(2.0))
         : packing_type == "bcc"    ? M_PI * std::sqrt(3.0) / 8.0
         : packing_type == "sc"     ? M_PI / 6.0
         : packing_type == "random" ? 1.0 - porosity
                                    : 0.64;
}

DirectionLaw direction_law_from_config(const Config& c, const std::string& prefix) {
  const std::string type = c.get_string("anisotropy.type");
  if (type == "none") return IsotropicDirection{};
  if (type == "cubic_harmonic") return make_cubic_harmonic_law(c.get_real(prefix + ".beta"));
  SpheroidDistribution d;
  d.axes = c.get_string(prefix + ".axes") == "111" ? AxisSet::u111 : AxisSet::u100;
  d.profile = c.get_string(prefix + ".profile") == "centred" ? SpheroidProfile::centred : SpheroidProfile::lobe;
  d.combine = c.get_string(prefix + ".combine") == "sum" ? Combiner::sum : Combiner::max;
  d.a_i = c.get_real(prefix + ".aspect");
  d.a_j = 1.0;
  return make_spheroid_law(d);
}

SlipModel slip_model_from_config(const Config& c) {
  SlipModel p;
  p.enabled = c.get_string("plasticity.model") == "slip";
  p.lattice = c.get_string("plasticity.lattice") == "bcc" ? Lattice::bcc : Lattice::fcc;
  p.law.crss = c.get_real("plasticity.crss");
  p.law.saturation_crss = c.get_real("plasticity.saturation_crss");
  p.law.hardening_modulus = c.get_real("plasticity.hardening_modulus");
  p.law.hardening_exponent = c.get_real("plasticity.hardening_exponent");
  p.law.rate_exponent = c.get_real("plasticity.rate_exponent");
  p.law.reference_rate = c.get_real("plasticity.reference_rate");
  p.latent_ratio = c.get_real("plasticity.latent_ratio");
  p.smoothing_passes = static_cast<int>(c.get_int("plasticity.smoothing_passes"));
  return p;
}

}  // namespace demcp
