// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_checks.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "demcp/util/error.hpp"

namespace demcp {

RunChecks::RunChecks(const System& s, const RunCheckSettings& settings)
    : settings_(settings), box_(bounding_box(s.elements.x_ref)), pieces_(s.elements.size()) {
  margin_ = settings.escape_margin * (box_.hi - box_.lo).maxCoeff();
  blow_up_margin_ = std::max(settings.escape_margin, blow_up_escape_margin) * (box_.hi - box_.lo).maxCoeff();
}

void RunChecks::warn_once(std::ostream& out, std::string message) {
  out << "demcp: warning: " << message << "\n";
  warnings_.push_back(std::move(message));
}

void RunChecks::at_record(const System& s, double ratio, std::ostream& warn) {
  if (s.time >= settings_.quasi_static_from) {
    ratio_max_ = std::max(ratio_max_, ratio);
    if (ratio > settings_.quasi_static_limit) {
      ++ratio_exceeded_records_;
      if (!ratio_first_step_) {
        ratio_first_step_ = s.step;
        warn_once(warn, fmt::format("step {}: the unbalanced-force ratio {:.3g} is above checks.quasi_static_limit "
                                    "{:g}: the test is not quasi-static, inertia carries part of the load and the "
                                    "curve depends on the loading rate (lower loading.velocity)",
                                    s.step, ratio, settings_.quasi_static_limit));
      }
    }
  }

  escaped_ = count_escaped(s.elements.x, s.elements.motion, box_, margin_);
  escaped_max_ = std::max(escaped_max_, escaped_);
  if (escaped_ > 0 && !escape_first_step_) {
    escape_first_step_ = s.step;
    warn_once(warn, fmt::format("step {}: {} free element(s) left the domain (more than {:.3g} m outside the "
                                "specimen's initial bounding box, or not finite)",
                                s.step, escaped_, margin_));
  }

  last_ = pieces_.count(s.bonds);
  pieces_max_ = std::max(pieces_max_, last_.pieces);
  if (last_.pieces > 1 && !separation_step_) {
    separation_step_ = s.step;
    warn_once(warn, fmt::format("step {}: the specimen separated into {} pieces joined by intact bonds (expected "
                                "when a tensile specimen fractures), and {} element(s) have no intact bond left",
                                s.step, last_.pieces, last_.free_elements));
  }
}

std::string blow_up(const BlowUpInputs& in) {
  if (static_cast<double>(in.escaped) > blow_up_escaped_fraction * static_cast<double>(in.elements))
    return fmt::format("{} of {} elements left the domain (more than {:g} % of them)", in.escaped, in.elements,
                       100 * blow_up_escaped_fraction);
  const double energy_bound = blow_up_energy_factor * std::max(in.grip_work, 0.0) + in.energy_floor;
  if (!(in.kinetic_energy_free <= energy_bound))
    return fmt::format("the kinetic energy {:.3g} J is above {:g} times the work the grips did, {:.3g} J (plus "
                       "{:.3g} J): energy came from nowhere",
                       in.kinetic_energy_free, blow_up_energy_factor, in.grip_work, in.energy_floor);
  const double slack = blow_up_length_slack * in.grip_gap0;
  if (!(in.extensometer_elongation <= in.grip_elongation + slack && in.extensometer_elongation >= -slack))
    return fmt::format("the extensometer's elongation {:.3g} m is beyond what the grips' {:.3g} m allows (± {:g} "
                       "of their gap, {:.3g} m)",
                       in.extensometer_elongation, in.grip_elongation, blow_up_length_slack, slack);
  return {};
}

double free_kinetic_energy(const System& s) {
  const Elements& e = s.elements;
  double k = 0;
  for (std::size_t el = 0; el < e.size(); ++el)
    if (e.motion[el] == Motion::free)
      k += 0.5 * (e.v[el].squaredNorm() / e.inv_mass[el] + e.omega[el].squaredNorm() / e.inv_inertia[el]);
  return k;
}

void RunChecks::check_bounds(const System& s, double extensometer_elongation, double grip_elongation,
                             double grip_gap0) const {
  // The grips carry the specimen's ends out of its initial box: the margin grows with their elongation.
  const std::size_t far = count_escaped(s.elements.x, s.elements.motion, box_,
                                        blow_up_margin_ + std::max(grip_elongation, 0.0));
  const std::string why = blow_up({.elements = s.elements.size(),
                                   .escaped = far,
                                   .kinetic_energy_free = free_kinetic_energy(s),
                                   .grip_work = grip_work_,
                                   .energy_floor = settings_.energy_floor,
                                   .extensometer_elongation = extensometer_elongation,
                                   .grip_elongation = grip_elongation,
                                   .grip_gap0 = grip_gap0});
  if (!why.empty())
    throw NumericalError(fmt::format("numerical failure at step {}: the run blew up: {} (time step too large? see "
                                     "dynamics.safety_factor and dynamics.timestep)",
                                     s.step, why));
}

namespace {
nlohmann::json step_or_null(const std::optional<std::uint64_t>& step) {
  return step ? nlohmann::json(*step) : nlohmann::json(nullptr);
}
std::optional<std::uint64_t> step_from(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<std::uint64_t>();
}
}  // namespace

void RunChecks::add_to_summary(nlohmann::json& j) const {
  j["quasi_static_limit"] = settings_.quasi_static_limit;
  j["quasi_static_ratio_max"] = ratio_max_;
  j["quasi_static_exceeded_records"] = ratio_exceeded_records_;
  j["quasi_static_first_exceeded_step"] = step_or_null(ratio_first_step_);
  j["grip_work_J"] = grip_work_;
  j["elements_escaped"] = escaped_;
  j["elements_escaped_max"] = escaped_max_;
  j["escape_first_step"] = step_or_null(escape_first_step_);
  j["pieces"] = last_.pieces;
  j["pieces_max"] = pieces_max_;
  j["largest_piece_elements"] = last_.largest;
  j["free_elements"] = last_.free_elements;
  j["separation_step"] = step_or_null(separation_step_);
  j["warnings"] = warnings_;
}

std::string RunChecks::save() const {
  nlohmann::json j;
  j["grip_work"] = grip_work_;
  j["ratio_max"] = ratio_max_;
  j["ratio_exceeded_records"] = ratio_exceeded_records_;
  j["ratio_first_step"] = step_or_null(ratio_first_step_);
  j["escape_first_step"] = step_or_null(escape_first_step_);
  j["separation_step"] = step_or_null(separation_step_);
  j["escaped"] = escaped_;
  j["escaped_max"] = escaped_max_;
  j["pieces"] = last_.pieces;
  j["pieces_max"] = pieces_max_;
  j["largest"] = last_.largest;
  j["free_elements"] = last_.free_elements;
  j["warnings"] = warnings_;
  return j.dump();
}

void RunChecks::restore(const std::string& text, const std::string& source) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.contains("grip_work"))
      throw InputError(source + ": written by an earlier demcp, whose run state has no grip work for the blow-up "
                                "checks; finish that run with the version that started it");
    grip_work_ = j.at("grip_work").get<double>();
    ratio_max_ = j.at("ratio_max").get<double>();
    ratio_exceeded_records_ = j.at("ratio_exceeded_records").get<std::uint64_t>();
    ratio_first_step_ = step_from(j.at("ratio_first_step"));
    escape_first_step_ = step_from(j.at("escape_first_step"));
    separation_step_ = step_from(j.at("separation_step"));
    escaped_ = j.at("escaped").get<std::size_t>();
    escaped_max_ = j.at("escaped_max").get<std::size_t>();
    last_.pieces = j.at("pieces").get<std::size_t>();
    pieces_max_ = j.at("pieces_max").get<std::size_t>();
    last_.largest = j.at("largest").get<std::size_t>();
    last_.free_elements = j.at("free_elements").get<std::size_t>();
    warnings_ = j.at("warnings").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": the run checks' state is malformed (" + e.what() + ")");
  }
}

}  // namespace demcp
