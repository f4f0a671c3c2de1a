// SPDX-License-Identifier: MIT
// The slip stage (plasticity.model: slip; docs/crystal_plasticity.md): per element, the Love–Weber
// stress of its bonds, the phenopowerlaw slip on its lattice's systems and the turn of its lattice;
// then every bond's reference state is carried along by the mean plastic deformation of its two ends,
// so that bonds carry only elastic strain. Per-element outputs, then per-bond updates, each written by
// its own loop index only: the same bits for any thread count.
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
  D.stress_v.assign(n, Mat3::Zero());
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

void slip_stage(System& s) {
  if (!slip_on(s)) return;
  const SlipModel& m = s.model.plasticity;
  const SlipSystems& systems = slip_systems(m.lattice);
  SlipData& D = s.slip;
  SlipState& st = s.slip_state;
  const BondAdjacency& adj = s.adjacency;
  const Bonds& Bc = s.bonds;
  const double dt = s.dt;
  const double beta = m.nonlocal_fraction;
  const auto n = static_cast<std::ptrdiff_t>(s.elements.size());
  // Pass 1: each element's own stress (times its volume), shear modulus and spin.
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    const Neighbourhood nb = gather_neighbourhood(s, el);
    D.stress_v[el] = 0.5 * (nb.stress_v + nb.stress_v.transpose());
    D.shear[el] = nb.shear_v / D.volume[el];
    D.spin[el] = dt * axial_vector(best_fit_velocity_gradient(nb.dv_x, nb.x_x));
  }
  // Pass 2: the stress resolved on the slip systems, (1 − β) the element's own + β that of the element
  // and its bonded neighbours together (Σ σV / Σ V), β = plasticity.nonlocal_fraction. One element's
  // Love–Weber stress follows its few force chains and scatters by tens of per cent under a uniform
  // strain; its neighbourhood's is nearer the material's. The own part keeps slip seeing a zig-zag
  // mode of neighbouring elements, which the neighbourhood mean is blind to (with β = 1 it grew until
  // a single crystal run blew up, docs/crystal_plasticity.md).
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    Mat3 stress_v = D.stress_v[el];
    double volume = D.volume[el];
    for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
      const std::uint32_t entry = adj.entries[k];
      const std::uint32_t b = entry >> 1;
      if (Bc.state[b] != BondState::intact) continue;
      const std::uint32_t other = (entry & 1u) ? Bc.i[b] : Bc.j[b];
      stress_v += D.stress_v[other];
      volume += D.volume[other];
    }
    const Mat3 sigma = (1 - beta) * D.stress_v[el] / D.volume[el] + beta * stress_v / volume;
    const Mat3& g = st.lattice[el];
    const Mat3 sigma_c = g * sigma * g.transpose();  // in the lattice frame
    const SlipStep step = slip_step(m.law, D.basis, mandel(sigma_c), st.crss[el], D.shear[el], dt);
    harden(m.law, D.hardening, step.dgamma, st.crss[el]);
    st.gamma[el] += step.dgamma;
    st.plastic_work[el] += D.volume[el] * step.tau.dot(step.dgamma);
    const Mat3 dLp = g.transpose() * plastic_increment(systems, step.dgamma) * g;
    D.dLp[el] = dLp;
    // The neighbourhood's spin over the step less the plastic spin turns the lattice.
    st.lattice[el] = rotate_lattice(g, D.spin[el], dLp);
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
