// SPDX-License-Identifier: MIT
// The slip stage (plasticity.model: slip; docs/crystal_plasticity.md): per element, the Love–Weber
// stress of its bonds smoothed within its grain, the phenopowerlaw slip on its lattice's systems, the
// plastic deformation smoothed the same way, and the turn of its lattice; then every bond's reference
// state is carried along by the mean smoothed plastic deformation of its two ends, so that bonds carry
// only elastic strain. Per-element outputs, then per-bond updates, each written by
// its own loop index only: the same bits for any thread count.
#include <algorithm>
#include <cmath>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/gather.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"

namespace demcp::backend {

namespace {

bool slip_on(const System& s) { return s.model.plasticity.enabled; }

// What one pass over an element's bonds gives: its bonds' Love–Weber stress and effective shear
// modulus (both still to be divided by the element's volume), and the sums of the best-fit velocity
// gradient of its neighbourhood.
struct Neighbourhood {
  Mat3 stress_v = Mat3::Zero();  // −½ Σ_b (f_j + f_manybody) ⊗ l  (N m)
  double shear_v = 0;            // ½ Σ_b l² (2 k_n + 3 k_s) A / 30  (N m)
  Mat3 dv_x = Mat3::Zero();      // Σ_b Δv ⊗ x
  Mat3 x_x = Mat3::Zero();       // Σ_b x ⊗ x
  int bonds = 0;                 // intact bonds
};

Neighbourhood gather_neighbourhood(const System& s, std::size_t el) {
  const BondAdjacency& adj = s.adjacency;
  const Bonds& B = s.bonds;
  const Elements& e = s.elements;
  Neighbourhood out;
  for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
    const std::uint32_t entry = adj.entries[k];
    const std::uint32_t b = entry >> 1;
    if (B.state[b] != BondState::intact) continue;
    ++out.bonds;
    const Vec3& l = B.branch_prev[b];  // x_j − x_i of this step's evaluation
    // Half of the bond's Love–Weber term −f_j ⊗ l goes to each end (the same at either end).
    out.stress_v -= 0.5 * (B.force_j[b] + manybody_pair_force(s, b)) * l.transpose();
    // The affine shear modulus of springs k_n, k_s on random directions is Σ l² (2k_n + 3k_s)/(30 V)
    // (Bathurst & Rothenburg, J. Appl. Mech. 55, 17 (1988)); half of each bond belongs here.
    const double area = bond_section(bond_radius(s, b)).area;
    out.shear_v += 0.5 * l.squaredNorm() * (2 * B.kn[b] + 3 * B.ks[b]) * area / 30.0;
    const bool j_end = entry & 1u;
    const std::uint32_t other = j_end ? B.i[b] : B.j[b];
    const Vec3 x = j_end ? Vec3(-l) : l;
    out.dv_x += (e.v[other] - e.v[el]) * x.transpose();
    out.x_x += x * x.transpose();
  }
  return out;
}

}  // namespace

void setup_slip(System& s) {
  SlipData& D = s.slip;
  if (!slip_on(s)) {
    D = SlipData{};
    s.slip_state = SlipState{};
    return;
  }
  const SlipModel& m = s.model.plasticity;
  const Elements& e = s.elements;
  const std::size_t n = e.size();
  D.basis = schmid_basis(m.lattice);
  D.hardening = hardening_matrix(m.lattice, m.latent_ratio);
  // V_e: the sphere's volume over the packing's solid fraction (a periodic cell: its volume shared
  // in proportion to the spheres'), the rule of the many-body term, so that Σ V_e σ_e is the
  // specimen's Love–Weber stress times its volume.
  D.volume.resize(n);
  double solid = 0;
  for (std::size_t el = 0; el < n; ++el) {
    D.volume[el] = 4.0 / 3.0 * M_PI * std::pow(e.radius[el], 3);
    solid += D.volume[el];
  }
  const double scale = s.cell.periodic ? s.cell.volume() / solid : 1.0 / s.model.manybody.solid_fraction;
  for (double& v : D.volume) v *= scale;
  D.dLp.assign(n, Mat3::Zero());
  D.stress.assign(n, Mat3::Zero());
  D.smoothed.assign(n, Mat3::Zero());
  D.bond_weight.assign(n, 0.0);
  D.shear.assign(n, 0.0);
  D.spin.assign(n, Vec3::Zero());
  SlipState& st = s.slip_state;
  if (st.size() == n) return;  // resumed: the checkpoint's state
  st.lattice.resize(n);
  for (std::size_t el = 0; el < n; ++el)
    st.lattice[el] = s.model.grain_g.empty() ? Mat3::Identity()
                                             : s.model.grain_g[static_cast<std::size_t>(e.grain[el])];
  st.crss.assign(n, SlipVector::Constant(m.law.crss));
  st.gamma.assign(n, SlipVector::Zero());
  st.plastic_work.assign(n, 0.0);
}

namespace {

// One pass of the neighbourhood smoothing S: out_e = in_e + Σ_k (w_ek / V_e)(in_k − in_e) over e's
// intact bonds to elements k of its own grain, w_ek = min(w_e, w_k) with w_e = ½ V_e / z_e. The
// weights are symmetric, so S is self-adjoint in the volume-weighted inner product (Σ V a·Sb =
// Σ V Sa·b); a uniform field passes unchanged, and S keeps at least half of each element's own value,
// so its eigenvalues lie in [0, 1]. Grain boundaries are not smoothed across: the misfit of the
// neighbouring grains' slip is what loads a polycrystal's grains beyond their own yield.
void smooth(const System& s, const std::vector<Mat3>& in, std::vector<Mat3>& out) {
  const SlipData& D = s.slip;
  const BondAdjacency& adj = s.adjacency;
  const Bonds& B = s.bonds;
  const auto& grain = s.elements.grain;
  const auto n = static_cast<std::ptrdiff_t>(in.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    Mat3 change = Mat3::Zero();
    for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
      const std::uint32_t entry = adj.entries[k];
      const std::uint32_t b = entry >> 1;
      if (B.state[b] != BondState::intact) continue;
      const std::uint32_t other = (entry & 1u) ? B.i[b] : B.j[b];
      if (grain[other] != grain[el]) continue;
      change += std::min(D.bond_weight[el], D.bond_weight[other]) * (in[other] - in[el]);
    }
    out[el] = in[el] + change / D.volume[el];
  }
}

}  // namespace

void smooth_element_field(const System& s, int passes, std::vector<Mat3>& field, std::vector<Mat3>& scratch) {
  for (int p = 0; p < passes; ++p) {
    smooth(s, field, scratch);
    field.swap(scratch);
  }
}

void slip_stage(System& s) {
  if (!slip_on(s)) return;
  const SlipModel& m = s.model.plasticity;
  const SlipSystems& systems = slip_systems(m.lattice);
  SlipData& D = s.slip;
  SlipState& st = s.slip_state;
  const double dt = s.dt;
  const auto n = static_cast<std::ptrdiff_t>(s.elements.size());
  // Pass 1: each element's own stress, shear modulus, spin and smoothing weight.
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    const Neighbourhood nb = gather_neighbourhood(s, el);
    D.stress[el] = 0.5 * (nb.stress_v + nb.stress_v.transpose()) / D.volume[el];
    D.shear[el] = nb.shear_v / D.volume[el];
    D.spin[el] = dt * axial_vector(best_fit_velocity_gradient(nb.dv_x, nb.x_x));
    D.bond_weight[el] = nb.bonds ? 0.5 * D.volume[el] / nb.bonds : 0.0;
  }
  // One element's Love–Weber stress follows its few force chains and scatters by tens of per cent
  // under a uniform strain. Slip is driven by the smoothed stress Sᵖσ and carries the bonds by the
  // smoothed plastic deformation SᵖΔL_p: with S self-adjoint, Σ V Sᵖσ : ΔL_p (the work of slip) is
  // Σ V σ : SᵖΔL_p (the energy the bonds give up), so slip neither creates nor loses energy on any mode.
  smooth_element_field(s, m.smoothing_passes, D.stress, D.smoothed);
  // Pass 2: slip on the systems of each element's lattice.
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    const Mat3& g = st.lattice[el];
    const Mat3 sigma_c = g * D.stress[el] * g.transpose();  // in the lattice frame
    const SlipStep step = slip_step(m.law, D.basis, mandel(sigma_c), st.crss[el], D.shear[el], dt);
    harden(m.law, D.hardening, step.dgamma, st.crss[el]);
    st.gamma[el] += step.dgamma;
    st.plastic_work[el] += D.volume[el] * step.tau.dot(step.dgamma);
    D.dLp[el] = g.transpose() * plastic_increment(systems, step.dgamma) * g;
  }
  smooth_element_field(s, m.smoothing_passes, D.dLp, D.smoothed);
  // Pass 3: the neighbourhood's spin less the plastic spin of the material turns the lattice.
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    st.lattice[el] = rotate_lattice(st.lattice[el], D.spin[el], D.dLp[el]);
  }
  carry_bond_references(s);
}

void carry_bond_references(System& s) {
  const SlipData& D = s.slip;
  // Each intact bond's reference state follows the mean plastic deformation ΔL̄ of its ends: the
  // plastic relative displacement Δu = ΔL̄ l of j's end moves the rest length by its normal part and
  // is taken out of the shear spring (which the next evaluation's relative displacement, slip
  // included, would otherwise load); the many-body reference vector is mapped by I + ΔL̄.
  Bonds& B = s.bonds;
  const auto nb = static_cast<std::ptrdiff_t>(B.size());
#pragma omp parallel for schedule(static) if (nb > 4096)
  for (std::ptrdiff_t bi = 0; bi < nb; ++bi) {
    const auto b = static_cast<std::uint32_t>(bi);
    if (B.state[b] != BondState::intact) continue;
    const Mat3 dL = 0.5 * (D.dLp[B.i[b]] + D.dLp[B.j[b]]);
    const Vec3& l = B.branch_prev[b];
    const Vec3 normal = l.normalized();
    const Vec3 du = dL * l;
    const double dn = normal.dot(du);
    B.rest_length[b] += dn;
    B.fs[b] += B.ks[b] * bond_section(bond_radius(s, b)).area * (du - dn * normal);
    B.ref_branch[b] += dL * B.ref_branch[b];
  }
  if (s.model.manybody.type != ManyBodyType::none) refresh_manybody_references(s);
}

double plastic_work(const System& s) {
  double w = 0;  // serial, in element order: the same bits for any thread count
  for (const double x : s.slip_state.plastic_work) w += x;
  return w;
}

}  // namespace demcp::backend
