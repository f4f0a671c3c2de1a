// SPDX-License-Identifier: MIT
#include "demcp/simulation/slip_outputs.hpp"

#include "demcp/backend/backend.hpp"
#include "demcp/crystal/orientation.hpp"

namespace demcp {

std::vector<VtuField> slip_frame_fields(const System& s, std::vector<std::vector<double>>& storage) {
  const SlipState& st = s.slip_state;
  if (st.size() == 0) return {};
  const std::size_t n = st.size();
  storage.assign(3, {});
  std::vector<double>&q = storage[0], &slip = storage[1], &crss = storage[2];
  q.resize(4 * n);
  slip.resize(n);
  crss.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Quat o = orientation_of(st.lattice[k]);
    q[4 * k] = o.w();
    q[4 * k + 1] = o.x();
    q[4 * k + 2] = o.y();
    q[4 * k + 3] = o.z();
    slip[k] = st.gamma[k].cwiseAbs().sum();
    crss[k] = st.crss[k].mean();
  }
  return {{"orientation", 4, q.data()}, {"accumulated_slip", 1, slip.data()}, {"crss_mean", 1, crss.data()}};
}

Quat gauge_orientation(const System& s, const TensileRig& rig) {
  const auto mean_z = [&](const std::vector<std::uint32_t>& ids) {
    double z = 0;
    for (const std::uint32_t e : ids) z += s.elements.x_ref[e].z();
    return ids.empty() ? 0.0 : z / static_cast<double>(ids.size());
  };
  const double lo = mean_z(rig.marker_low), hi = mean_z(rig.marker_high);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero(), first = Eigen::Vector4d::Zero();
  for (std::size_t k = 0; k < s.slip_state.size(); ++k) {
    const double z = s.elements.x_ref[k].z();
    if (z < lo || z > hi) continue;
    const Quat o = orientation_of(s.slip_state.lattice[k]);
    Eigen::Vector4d v(o.w(), o.x(), o.y(), o.z());
    if (first.isZero()) first = v;
    sum += v.dot(first) < 0 ? Eigen::Vector4d(-v) : v;
  }
  if (sum.isZero()) return Quat::Identity();
  sum.normalize();
  if (sum[0] < 0) sum = -sum;
  return Quat(sum[0], sum[1], sum[2], sum[3]);
}

void add_slip_summary(nlohmann::json& j, const System& s, const TensileRig& rig) {
  if (s.slip_state.size() == 0) return;
  const Quat q = gauge_orientation(s, rig);
  j["gauge_orientation"] = {q.w(), q.x(), q.y(), q.z()};
  j["plastic_work_J"] = backend::plastic_work(s);
}

}  // namespace demcp
