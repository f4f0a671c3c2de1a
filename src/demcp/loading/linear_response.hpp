// SPDX-License-Identifier: MIT
// The linear response of a system about its current state, matrix-free: Hessian-vector products
// from central differences of the engine's own forces (every force law the time step runs, with the
// bonds' incremental history restored before each evaluation), and a static solver on them.
// Used by the stability check (Lanczos) and the elastic probe (conjugate gradient).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "demcp/model/system.hpp"

namespace demcp {

using DofVector = Eigen::VectorXd;  // 6 unknowns per free element

// Free elements in index order; the unknowns are 6 per free element (translation, rotation).
std::vector<std::uint32_t> free_elements(const System& s);

// Per-element sums of bond (and many-body) stiffness, translation (N/m) and rotation (N m/rad):
// the diagonal bound of the critical time step, also the Jacobi preconditioner of the static solve.
struct ElementStiffness {
  std::vector<double> translation, rotation;
};
ElementStiffness element_stiffness(const System& s);

// A·v = S H S v with H = −∂(f, t)/∂(x, θ) over the free elements and S a diagonal scaling (6 per
// free element): S = M^-1/2 gives the mass-weighted Hessian, S = diag(K)^-1/2 the Jacobi-
// preconditioned one. Central differences on a scratch copy with damping and failure off.
class HessianProduct {
 public:
  // `displacement`: the largest element displacement (or rotation × radius) of a product, in mean radii.
  HessianProduct(const System& s, DofVector scale, double displacement);

  const std::vector<std::uint32_t>& free() const { return free_; }
  const DofVector& scale() const { return scale_; }
  const System& reference() const { return reference_; }
  Eigen::Index size() const { return scale_.size(); }

  void apply(const DofVector& v, DofVector& out);

  // The scratch system with the free elements displaced to q = h S v from the reference (rotations
  // through the bonds' incremental history, as a time step applies them) and its forces evaluated.
  const System& displaced(const DofVector& v, double h);

 private:
  void forces(const DofVector& v, double h, DofVector& out);  // S (f, t) at q = h S v

  System reference_, work_;
  std::vector<std::uint32_t> free_;
  DofVector scale_, plus_;
  double length_ = 0;
};

// Orthonormal zero-energy modes in the scaled coordinates, present only when nothing is held: the 3
// rigid translations (and, for an open body, the 3 rigid rotations).
std::vector<DofVector> rigid_modes(const System& s, const HessianProduct& A);
void project_out(const std::vector<DofVector>& basis, DofVector& w);

// out = S (f, t) of the free elements of `s` as they are, in A's scaled coordinates (A's unknowns).
void scaled_forces(const System& s, const HessianProduct& A, DofVector& out);

// Jacobi scaling S = diag(K)^-1/2 from the element stiffness sums, 6 per free element; an unknown
// without stiffness gets 0 (it is left out).
DofVector jacobi_scale(const System& s);

struct ConjugateGradientResult {
  int iterations = 0;
  bool negative_curvature = false;  // a search direction lowered the energy
};

// Solves A y = r by conjugate gradient from y = 0 in the rigid modes' complement, until the mean
// unbalanced force and moment of the residual (residual_ratio) over `bond_force` is below
// `tolerance` or after `max_iterations`; stops early on a direction without curvature (a mechanism,
// or an unstable mode). On return r is the residual r - A y.
ConjugateGradientResult conjugate_gradient(HessianProduct& A, const std::vector<DofVector>& rigid, DofVector& r,
                                           DofVector& y, double bond_force, double tolerance, int max_iterations);

// Mean unbalanced force / mean bond force of a residual r = S (f, t) in the scaled coordinates; an
// element's unbalanced force counts its moment as M/R (unbalanced_magnitude, model/system.hpp), as
// the run's quasi-static measure does.
double residual_ratio(const DofVector& r, const HessianProduct& A, double bond_force);

struct StaticSettings {
  double tolerance = 1e-8;    // stop at mean unbalanced force / mean bond force below this
  int max_iterations = 20000;  // conjugate-gradient iterations per solve, all passes together
  double displacement = 1e-6;  // the Hessian-vector products' perturbation, in mean radii
};

struct StaticResult {
  int iterations;   // conjugate-gradient iterations (each one Hessian-vector product, two force evaluations)
  double residual;  // final mean unbalanced force / mean bond force
  bool negative_curvature = false;  // a search direction lowered the energy: the state is unstable
};

// Moves the free elements of `s` (velocities zeroed) to the equilibrium of its forces linearised about
// the current state: Jacobi-preconditioned conjugate gradient on H u = f, rigid modes projected out,
// then u applied as one increment (the bonds' history updated as a time step would). Newton passes
// repeat this on the remaining force until the residual is below the tolerance (the linearisation is
// exact to O(u²), so one pass does at small strain). Fixed operation order: the same bits for any
// thread count. Grips and other held elements stay where they are.
StaticResult solve_static(System& s, const StaticSettings& settings);

}  // namespace demcp
