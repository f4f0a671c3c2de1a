// SPDX-License-Identifier: MIT
// Calibration of the anisotropic pair-bond model (docs/model.md §4): the elastic constants of a periodic
// assembly (docs/derivations.md §4), real materials' constants (data/cubic_elastic_constants.csv), fitting
// the direction laws to them, and the map of the reachable (C12/C11, C44/C11) domain (docs/model.md §4).
// Library side of `demcp elastic`, `demcp fit` and `demcp map`.
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "demcp/config/config.hpp"
#include "demcp/core/math.hpp"
#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/crystal/direction_stiffness.hpp"
#include "demcp/model/system.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/loading/stability.hpp"

namespace demcp {

// ---- Elastic constants of an assembly ---------------------------------------------------------

struct ElasticReport {
  Mat6 C_sample;     // relaxed, symmetrised, sample frame (Pa)
  Mat6 C_unrelaxed;  // the probe's affine (Born) part, sample frame (Pa)
  CubicFit crystal;  // cubic fit of C_sample rotated into grain 0's crystal frame
  // The constants `demcp elastic` reports (stiffness.json's C11_Pa ... cubic_residual): `crystal`
  // where the model defines a crystal frame (has_crystal_frame), else the cubic fit of C_sample.
  bool crystal_frame;
  CubicFit headline;
  Isotropic iso;     // isotropic projection of C_sample (polycrystals)
  double asymmetry;  // ||C - C^T|| / ||C|| before symmetrisation
  int relax_iterations;   // most conjugate-gradient iterations over the 6 strain components
  double relax_residual;  // largest final unbalanced-force ratio
  bool relaxed;  // every relaxation ended on its tolerance or at a mechanism, none on elastic.max_iterations
                 // or an unstable mode: C is the relaxed stiffness
  bool negative_curvature;  // a relaxation met an unstable mode: the cell is not stable
  double born_min_eigenvalue;  // smallest eigenvalue of C_sample's Mandel form (Pa): > 0 is Born-stable
  double nonlinearity;  // affine_nonlinearity at the probe's strain: above kProbeNonlinearity, C is a secant
  std::optional<StabilityReport> stability;  // the Hessian check of the cell, when asked for
  std::size_t elements, bonds;
};

// The configuration the probe runs: `config` with specimen.shape = periodic and, unless the user set
// specimen.size, a cubic cell holding about elastic.cell_elements elements of the configured radii
// and porosity (default 1 200: one probe then takes about a second on one core).
Config probe_config(const Config& config);

// The probe settings of the elastic.* keys.
ProbeSettings probe_settings(const Config& config);

// Whether the model's elastic response has a crystal frame: a single grain whose orientation the
// bonds or the many-body term see (a direction-dependent stiffness law, or a cubic ΔC). Otherwise
// (isotropic laws, or several grains) grain 0's orientation is an arbitrary rotation, and constants
// in its frame mean nothing: a lattice's cubic axes are the sample's.
bool has_crystal_frame(const Model& model);

// C of a periodic system at rest by the probe; `reference` is not changed.
ElasticReport measure_elastic(const System& reference, const ProbeSettings& settings);

// How far the affine response at ±h is from linear: the largest |σ(+h) + σ(−h) − 2σ(0)| over the six
// strain components, relative to the largest |σ(+h) − σ(−h)| (Voigt stresses of the cell strained
// affinely by ±h, bond failure off as in the probe). A smooth response gives O(h); a contact that
// opens, or a strain so large that the geometry changes, gives order 1.
double affine_nonlinearity(const System& reference, double h);

// `demcp elastic` warns above this: the response is then not linear over ±h (a random packing of the
// default bonds gives 0.235 h, so from h ≈ 4e-3 on; metals yield at strains of about 1e-3).
inline constexpr double kProbeNonlinearity = 1e-3;

// build_assembly(probe_config(config)) and measure_elastic with the elastic.* settings; with
// check_stability, also the stability check of the cell at rest (`demcp elastic --check-stability`).
// on_phase is told what starts: the assembly, the probe, the stability check.
ElasticReport elastic_report(const Config& config, bool check_stability = false,
                             const std::function<void(const std::string& phase)>& on_phase = {});

// Stable when all hold: C is positive definite (homogeneous strains, which the periodic cell's
// Hessian does not contain), the Hessian has no negative eigenvalue (every other mode, when checked)
// and no relaxation of the probe met negative curvature.
bool stable(const ElasticReport& report);

// stiffness.json: C_voigt_Pa, C11_Pa, C12_Pa, C44_Pa, zener, cubic_residual (the headline
// constants) and frame ("crystal" or "sample": where they are taken), asymmetry, K_Pa, G_Pa, plus
// relax_iterations, elements, bonds, born_min_eigenvalue_Pa and, when checked, stability (Hessian
// extremes and the verdict).
std::string stiffness_json(const ElasticReport& report);

// Affine stiffness (docs/derivations.md eq. 1.1) of the system's intact bonds as they are: their own
// directions, lengths and stored stiffnesses, sample frame. The relaxed C of a random packing lies below it.
Mat6 bond_network_affine_stiffness(const System& s);

// ---- Reference materials ----------------------------------------------------------------------

struct CubicTarget {
  double C11, C12, C44;  // Pa
};

struct MaterialEntry {
  std::string id, name;
  std::string structure;  // fcc, bcc, B2, rock salt, ... (the table's column)
  CubicTarget constants;  // Pa
};

// Metals and alloys of the table: the fcc, bcc, B2 and γ/γ′ rows.
bool is_metal(const MaterialEntry& m);

// Every row of data/cubic_elastic_constants.csv (found by resource_dir), in file order, constants
// converted from GPa to Pa.
std::vector<MaterialEntry> material_table();

// The constants of one id of that table; an unknown id is an InputError listing the valid ids.
CubicTarget material_constants(const std::string& id);

// A target the fits accept, checked in this order: finite; Born-stable (C11 - C12 > 0, C11 + 2 C12 > 0,
// C44 > 0, else "not a stable cubic crystal"); of a crystal's magnitude (|C11|, |C44| from 1 MPa to 10 TPa,
// |C12| up to 10 TPa). Otherwise an InputError naming the three constants.
void require_valid_target(const CubicTarget& target);

// ---- Fitting the pair model -------------------------------------------------------------------

// The parameters the fit varies (docs/model.md §4): the normal and shear direction laws, the bond modulus
// and the normal/shear stiffness ratio.
struct PairModel {
  SpheroidDistribution normal;
  SpheroidDistribution shear;
  double modulus;          // bonds.modulus (Pa)
  double stiffness_ratio;  // bonds.stiffness_ratio, k̄n / k̄s
};

// The family the fit and the map use: lobe spheroids with the max envelope (docs/model.md §4), the
// normal law on `normal_axes` and the shear law on the other axis set, both with `aspect`. Shear
// stiffest where the normal stiffness is softest widens the reachable Zener range (docs/derivations.md
// §1.5: the anisotropy enters through B = K_n0 beta_n - K_s0 beta_s).
PairModel pair_family(AxisSet normal_axes, double aspect, double modulus, double stiffness_ratio);

// The configuration keys (anisotropy.*, bonds.modulus, bonds.stiffness_ratio) and their values, as
// --set would take them.
std::vector<std::pair<std::string, std::string>> pair_model_settings(const PairModel& p);
Config with_pair_model(const Config& config, const PairModel& p);

// `reference` with the pair model's laws and parameters and every bond's stiffness re-evaluated from
// its direction, at rest; the time step follows the new critical step.
System apply_pair_model(const System& reference, const PairModel& p, double safety);

// Bond fabric of a single crystal, in grain 0's crystal frame: what the affine estimate needs.
struct BondFabric {
  std::vector<Vec3> n;           // unit bond direction, crystal frame
  std::vector<double> geometry;  // A_b / (R_i + R_j): k_n = modulus * geometry * normal factor (m)
  std::vector<double> weight;    // l_b^2 / V (1/m)
};
BondFabric crystal_bond_fabric(const System& s);

// Affine C of the fabric under the pair model, crystal frame (Pa).
Mat6 affine_pair_stiffness(const BondFabric& fabric, const PairModel& p);

// Called as probe `probe` (1-based) of at most `probes` starts: the probes are a fit's or a map's long part.
using ProbeProgress = std::function<void(int probe, int probes)>;

struct FitOptions {
  int probe_iterations = 3;  // measured corrections after the affine first fit (at most 1 + this probes)
  double tolerance = 0.05;   // a target counts as reached when every relative error is within this
  double converged = 0.01;   // no further probes once every relative error is within this
  ProbeProgress on_probe;    // told as each probe starts (the command line's progress line)
};

struct FitIteration {
  PairModel parameters;
  CubicTarget affine;    // affine estimate at these parameters (pair fits)
  CubicTarget measured;  // the probe's C at these parameters
  CubicTarget delta{};   // ΔC of the many-body term, crystal frame (many-body fits; zero for pairs)
};

struct FitResult {
  CubicTarget target;
  CubicTarget achieved;           // measured with the probe at `parameters`
  std::array<double, 3> rel_error;  // (achieved - target) / target for C11, C12, C44
  bool reachable;                 // every |rel_error| <= tolerance
  std::string reason;             // why not, when not reachable
  PairModel parameters;           // pair fits: the fitted laws; many-body fits: only the modulus
  std::string model = "pair";     // pair | manybody
  ManyBodyModel manybody{};       // the fitted term (type none for pair fits)
  std::optional<StabilityReport> stability;  // of the fitted crystal (many-body fits)
  // The configuration keys the fit sets, as --set takes them (on top of the base configuration).
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<FitIteration> iterations;
  std::size_t elements, bonds;
};

// The single-crystal periodic cell the fits and the map run on: probe_config(base), grains.count 1.
Config fit_cell_config(const Config& base);

// Fits pair_family to the target on the single-crystal periodic packing of probe_config(base) (its
// seed, grains.count forced to 1), the axis set chosen by the target's Zener ratio: an affine first
// fit over the packing's own bond fabric, then probes, each correcting the affine model by the
// measured relaxation (a secant update over the probes so far) and the modulus rescaled exactly
// (C is proportional to it). Out of reach, the best measured point (least RMS relative error) is
// returned with reachable = false and the reason. Deterministic for a given seed.
FitResult fit_pair_model(const CubicTarget& target, const Config& base, const FitOptions& options = {});

// Fits the local-strain term (docs/derivations.md §2.3) on top of the base configuration's own pair bonds, on
// the same cell as fit_pair_model. The pair part keeps its laws; its modulus is set so that it carries
// exactly the cubic mode (bulk K, tetragonal C', shear C44) it has least of relative to the target, so
// the first ΔC = C_target − C_pair is positive semi-definite and cannot destabilise. ΔC is then
// corrected mode by mode from the measured C (a secant on each mode's response to its ΔC, which
// relaxation makes less than 1). The fitted crystal gets the stability check; an unstable or
// unconverged fit is reported not reachable, with the reason. Sets bonds.modulus and manybody.*.
inline const FitOptions kManyBodyFitOptions{.probe_iterations = 4, .tolerance = 0.02, .converged = 0.01, .on_probe = {}};
FitResult fit_manybody_model(const CubicTarget& target, const Config& base,
                             const FitOptions& options = kManyBodyFitOptions);

// What a many-body fit needs besides the target, shared by fits to several targets on one base: the
// fit cell with its pair bonds at rest and their measured C.
struct ManyBodyFitCell {
  System paired;
  ElasticReport pair_alone;
  ProbeSettings settings;
  double safety;
};
ManyBodyFitCell manybody_fit_cell(const Config& base);
FitResult fit_manybody_model(const CubicTarget& target, const ManyBodyFitCell& cell,
                             const FitOptions& options = kManyBodyFitOptions);

// fit.json: target, achieved (C11_Pa, C12_Pa, C44_Pa), rel_error, reachable, reason,
// parameters (config keys), model (pair | manybody), iterations, and stability for many-body fits.
std::string fit_json(const FitResult& result);

// ---- Reachable domain -------------------------------------------------------------------------

struct DomainPoint {
  AxisSet axes;            // normal-stiffness spheroids: 3 along <100> or 4 along <111>; shear on the other set
  double aspect;           // a_i / a_j of both laws
  double stiffness_ratio;  // k̄n / k̄s
  bool probe;              // measured with the probe (else the affine estimate)
  double C11, C12, C44, residual;
};

struct DomainMap {
  std::vector<DomainPoint> points;
};

struct DomainSample {
  AxisSet axes;
  double aspect, stiffness_ratio;
};

struct DomainOptions {
  std::vector<double> aspects{0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0};
  std::vector<double> stiffness_ratios{0.5, 1.0, 1.5, 2.5, 4.0, 10.0, 100.0};
  // Points re-measured with the probe.
  std::vector<DomainSample> probes{{AxisSet::u100, 2.0, 2.5}, {AxisSet::u100, 8.0, 2.5}, {AxisSet::u100, 4.0, 100.0},
                                   {AxisSet::u111, 2.0, 2.5}, {AxisSet::u111, 8.0, 2.5}, {AxisSet::u111, 4.0, 100.0}};
  ProbeProgress on_probe;  // told as each probe starts
};

// Sweeps pair_family over both axis sets x aspects x stiffness ratios with the affine estimate over the
// bond fabric of the single-crystal packing of probe_config(base), then measures the `probes` samples
// with the probe (their C read in the crystal frame).
DomainMap domain_map(const Config& base, const DomainOptions& options = {});

// domain.csv: normal_axes,shear_axes,aspect,stiffness_ratio,method,C11_Pa,C12_Pa,C44_Pa,C12_over_C11,
// C44_over_C11,zener,cubic_residual (method = affine | probe; C at the configured bonds.modulus).
void write_domain_csv(const DomainMap& map, const std::filesystem::path& path);

}  // namespace demcp
