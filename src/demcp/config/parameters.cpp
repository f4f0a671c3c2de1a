// SPDX-License-Identifier: MIT
// Every configuration key, declared once. Add a key by adding one entry below; the
// reader, --set, the resolved config.yaml and docs/config.md (regenerate it with
// demcp_config_docs) follow from it. Fields in declaration order: key, type, unit, default_value,
// min, max, min_exclusive, max_exclusive, list_length, choices, doc; a range left out is open.
#include "demcp/config/schema.hpp"

namespace demcp {

const std::vector<ParamSpec>& parameter_table() {
  using enum ParamType;
  static const std::vector<ParamSpec> table = {
      {.key = "name", .type = string, .default_value = "default",
       .doc = "Run name; outputs go to results/<name>/ (results/<name>-2/, -3/... when taken) unless "
              "--out is given. Not empty, '.' or '..', and no '/' or control character."},
      {.key = "seed", .type = integer, .default_value = "1", .min = 0,
       .doc = "Seed of every random choice (packing, grain seeds, orientations); the same seed "
              "reproduces a run."},

      {.key = "packing.type", .type = choice, .default_value = "random",
       .choices = {"random", "sc", "fcc", "bcc", "file"},
       .doc = "Element placement: random dense packing (docs/model.md §2.1), simple, face-centred or "
              "body-centred cubic lattice, or read from packing.file."},
      {.key = "packing.file", .type = string, .default_value = "",
       .doc = "Packing read when packing.type is file: `x y z r` lines (Yade SpherePack export) or "
              "a CSV with header x,y,z,radius, in m."},
      {.key = "packing.radius_min", .type = real, .unit = "m", .default_value = "1.5e-4",
       .min = 0, .min_exclusive = true,
       .doc = "Smallest element radius R_min of a random packing."},
      {.key = "packing.radius_max", .type = real, .unit = "m", .default_value = "2.5e-4",
       .min = 0, .min_exclusive = true,
       .doc = "Largest element radius R_max of a random packing; radii are drawn uniformly from "
              "[R_min, R_max]."},
      {.key = "packing.porosity", .type = real, .default_value = "0.36", .min = 0.25, .max = 0.6,
       .doc = "Target porosity (void volume fraction) of a random packing."},
      {.key = "packing.lattice_cells", .type = real_list, .default_value = "[4, 4, 4]", .min = 1,
       .list_length = 3,
       .doc = "Lattice cells along x, y and z for the sc, fcc and bcc packings."},

      {.key = "specimen.shape", .type = choice, .default_value = "dogbone",
       .choices = {"dogbone", "cylinder", "box", "periodic"},
       .doc = "Specimen carved from the packing: round dog-bone (ASTM E8 proportions), cylinder, "
              "box, or the whole periodic cell."},
      {.key = "specimen.gauge_diameter", .type = real, .unit = "m", .default_value = "5e-3",
       .min = 0, .min_exclusive = true,
       .doc = "Diameter D of the dog-bone gauge section, or of the cylinder."},
      {.key = "specimen.gauge_length", .type = real, .unit = "m", .default_value = "0", .min = 0,
       .doc = "Length of the dog-bone gauge section, or of the cylinder; 0 means 4 D."},
      {.key = "specimen.fillet_radius", .type = real, .unit = "m", .default_value = "0", .min = 0,
       .doc = "Radius of the shoulder fillet between gauge section and grips; 0 means D."},
      {.key = "specimen.grip_diameter", .type = real, .unit = "m", .default_value = "0", .min = 0,
       .doc = "Diameter of each dog-bone grip end; 0 means 1.5 D."},
      {.key = "specimen.grip_length", .type = real, .unit = "m", .default_value = "0", .min = 0,
       .doc = "Length of each dog-bone grip end; 0 means D."},
      {.key = "specimen.size", .type = real_list, .unit = "m",
       .default_value = "[4e-3, 4e-3, 8e-3]", .min = 0, .min_exclusive = true, .list_length = 3,
       .doc = "Edge lengths along x, y and z of the box specimen, or of the periodic cell a random "
              "packing fills."},

      {.key = "material.density", .type = real, .unit = "kg/m^3", .default_value = "8370",
       .min = 1, .max = 1e5,
       .doc = "Mass density ρ; element mass m = ρ·4/3·πR³ (docs/model.md §1). The range spans every solid "
              "(osmium, the densest, is 22 590); outside it the time step or the forces leave the "
              "floating-point range."},

      {.key = "bonds.gap_tolerance", .type = real, .default_value = "0.1", .min = 0,
       .doc = "Bonding gap g_b: pairs whose surface gap is at most this fraction of their mean "
              "radius are bonded (docs/model.md §2.4)."},
      {.key = "bonds.radius_multiplier", .type = real, .default_value = "0.9", .min = 0,
       .max = 1, .min_exclusive = true,
       .doc = "λ̄: bond radius R̄ = λ̄·min(R_i, R_j) (docs/model.md §3)."},
      {.key = "bonds.modulus", .type = real, .unit = "Pa", .default_value = "200e9", .min = 0,
       .min_exclusive = true,
       .doc = "Bond modulus Ē (PFC emod): normal stiffness per unit area k̄_n = Ē/(R_i + R_j)."},
      {.key = "bonds.stiffness_ratio", .type = real, .default_value = "2.5", .min = 0,
       .min_exclusive = true,
       .doc = "k̄_n/k̄_s, normal over shear stiffness per unit area."},
      {.key = "bonds.moment_factor", .type = real, .default_value = "1.0", .min = 0,
       .doc = "Multiplier on the bending (k̄_n·I) and twisting (k̄_s·J) stiffness; 0 leaves a "
              "bond that carries no moment."},
      {.key = "bonds.moment_contribution", .type = real, .default_value = "1.0", .min = 0,
       .max = 1,
       .doc = "β̄: weight of the bending and twisting moments in the rim stresses σ and τ "
              "(docs/model.md §3)."},
      {.key = "bonds.tensile_strength", .type = real, .unit = "Pa", .default_value = "1.5e9",
       .min = 0, .max = 1e13, .min_exclusive = true,
       .doc = "σ_c: a bond breaks in tension when its rim stress σ ≥ σ_c (at most 10 TPa, a hundred "
              "times any metal's ideal strength; bonds.break_in_tension: false makes bonds unbreakable)."},
      {.key = "bonds.shear_strength", .type = real, .unit = "Pa", .default_value = "1.5e9",
       .min = 0, .max = 1e13, .min_exclusive = true,
       .doc = "Cohesion c: a bond breaks in shear when τ ≥ τ_c = c − σ·tanφ (at most 10 TPa, as "
              "tensile_strength)."},
      {.key = "bonds.friction_angle_deg", .type = real, .unit = "deg", .default_value = "0",
       .min = 0, .max = 89,
       .doc = "Friction angle φ of the shear strength τ_c = c − σ·tanφ."},
      {.key = "bonds.break_in_tension", .type = boolean, .default_value = "true",
       .doc = "Let bonds fail in tension (the paper's hardening runs switch it off)."},
      {.key = "bonds.break_in_shear", .type = boolean, .default_value = "true",
       .doc = "Let bonds fail in shear."},
      {.key = "bonds.reform", .type = boolean, .default_value = "true",
       .doc = "Re-create a failed bond at once, stress-free, while the pair is within "
              "reform_limit of its bonded geometry (the paper's plasticity, docs/model.md §5)."},
      {.key = "bonds.reform_limit", .type = real, .default_value = "0.1", .min = 0,
       .doc = "δ_max as a fraction of the pair's mean radius: a failed bond further from its "
              "bonded geometry stays broken for good."},
      {.key = "bonds.rewiring", .type = boolean, .default_value = "false",
       .doc = "Bond elements that come within the bonding gap during deformation (beyond the "
              "paper, docs/model.md §5): stress-free at creation, with the stiffness of their direction "
              "in the crystal frame; pairs with a bond in any state, even one failed for good, "
              "get none."},
      {.key = "bonds.rewiring_interval", .type = integer, .default_value = "50", .min = 1, .max = 1e9,
       .doc = "Steps between rewiring searches: a pair that comes within the bonding gap is bonded "
              "at most this many steps later, where it then is."},

      {.key = "contact.enabled", .type = boolean, .default_value = "false",
       .doc = "Compression-only contact between unbonded touching elements, against "
              "interpenetration after failure (off in the paper's cases)."},
      {.key = "contact.modulus", .type = real, .unit = "Pa", .default_value = "200e9", .min = 0,
       .min_exclusive = true,
       .doc = "Modulus of that contact, in the convention of bonds.modulus."},

      {.key = "anisotropy.type", .type = choice, .default_value = "none",
       .choices = {"none", "spheroid", "cubic_harmonic"},
       .doc = "Bond stiffness against direction in the crystal frame: isotropic, spheroid "
              "distributions (paper Fig. 3) or k̄(n) = k̄₀[1 + β(n₁⁴+n₂⁴+n₃⁴ − 3/5)] (docs/model.md §4)."},
      {.key = "anisotropy.normal.axes", .type = choice, .default_value = "100",
       .choices = {"100", "111"},
       .doc = "Normal stiffness: spheroids along the 3 <100> axes (Zener ratio below 1) or the 4 "
              "<111> axes (above 1)."},
      {.key = "anisotropy.normal.profile", .type = choice, .default_value = "lobe",
       .choices = {"lobe", "centred"},
       .doc = "Normal stiffness: spheroids touching the origin (lobes) or centred on it "
              "(docs/model.md §4)."},
      {.key = "anisotropy.normal.combine", .type = choice, .default_value = "max",
       .choices = {"max", "sum"},
       .doc = "Normal stiffness: the envelope (max) or the sum of the spheroids."},
      {.key = "anisotropy.normal.aspect", .type = real, .default_value = "2.0", .min = 0,
       .min_exclusive = true,
       .doc = "Normal stiffness: spheroid aspect ratio a_i/a_j (along the axis over across it)."},
      {.key = "anisotropy.normal.beta", .type = real, .default_value = "0", .min = -2.5,
       .max = 3.75,
       .doc = "Normal stiffness: β of the cubic harmonic; the range keeps k̄ ≥ 0 in every "
              "direction."},
      {.key = "anisotropy.shear.axes", .type = choice, .default_value = "100",
       .choices = {"100", "111"},
       .doc = "Shear stiffness: spheroids along the 3 <100> axes (Zener ratio below 1) or the 4 "
              "<111> axes (above 1)."},
      {.key = "anisotropy.shear.profile", .type = choice, .default_value = "lobe",
       .choices = {"lobe", "centred"},
       .doc = "Shear stiffness: spheroids touching the origin (lobes) or centred on it "
              "(docs/model.md §4)."},
      {.key = "anisotropy.shear.combine", .type = choice, .default_value = "max",
       .choices = {"max", "sum"},
       .doc = "Shear stiffness: the envelope (max) or the sum of the spheroids."},
      {.key = "anisotropy.shear.aspect", .type = real, .default_value = "2.0", .min = 0,
       .min_exclusive = true,
       .doc = "Shear stiffness: spheroid aspect ratio a_i/a_j (along the axis over across it)."},
      {.key = "anisotropy.shear.beta", .type = real, .default_value = "0", .min = -2.5,
       .max = 3.75,
       .doc = "Shear stiffness: β of the cubic harmonic; the range keeps k̄ ≥ 0 in every "
              "direction."},

      {.key = "grains.count", .type = integer, .default_value = "1", .min = 1, .max = 1e7,
       .doc = "Number of grains, Voronoi cells from random seeds; 1 is a single crystal. At most one "
              "grain per element (checked at assembly)."},
      {.key = "grains.tess_file", .type = string, .default_value = "",
       .doc = "Neper .tess file with the grain seeds and orientations; empty: random seeds."},
      {.key = "grains.mean_size", .type = real, .unit = "m", .default_value = "0", .min = 0,
       .doc = "Mean grain size, the diameter of the sphere of a grain's mean volume: the number of "
              "grains is the volume of the elements' bounding box over that volume (at least 1); 0 "
              "uses grains.count. Give one of the two."},
      {.key = "grains.orientation", .type = choice, .default_value = "random",
       .choices = {"random", "fixed", "file"},
       .doc = "Grain orientations: uniformly random, every grain at grains.euler_deg, or one per "
              "grain from grains.orientation_file."},
      {.key = "grains.orientation_file", .type = string, .default_value = "",
       .doc = "CSV with one orientation per grain, in grain order: header phi1, Phi, phi2 (Bunge "
              "Euler angles, degrees) or w, x, y, z (unit quaternion, w first; passive, DAMASK "
              "convention). Used when grains.orientation is file."},
      {.key = "grains.boundary_bonds", .type = choice, .default_value = "mean",
       .choices = {"mean", "contact_grain"},
       .doc = "Direction law of a bond between two grains: mean, the mean of both grains' factors "
              "(docs/model.md §4); contact_grain, the factors of the grain whose element centre is nearer "
              "the bond's contact point (the smaller element), so every bond keeps a crystal's full "
              "anisotropy. A polycrystal's relaxed K and G reach the single crystal's and the "
              "Hashin-Shtrikman bounds with contact_grain; mean makes them about 1 % stiffer at 80-270 "
              "elements per grain (README)."},
      {.key = "grains.euler_deg", .type = real_list, .unit = "deg", .default_value = "[0, 0, 0]",
       .list_length = 3,
       .doc = "Bunge Euler angles (φ1, Φ, φ2) used when grains.orientation is fixed."},

      {.key = "hardening.scheme", .type = choice, .default_value = "none",
       .choices = {"none", "self", "neighbour", "next_nearest", "exponential"},
       .doc = "Shear-strength increase τ_c ← τ_c(1 + h) on each reformation (docs/model.md §5): none, "
              "the reformed bond only, also its neighbours, also theirs, or decaying with distance."},
      {.key = "hardening.self_increment", .type = real, .default_value = "0.016", .min = 0, .max = 1,
       .doc = "h_self: increase of the reformed bond (self, neighbour and next_nearest schemes); at "
              "most 1, a doubling per reformation, as for every increment: a larger one is no "
              "hardening law and overflows the strengths within a few hundred reformations."},
      {.key = "hardening.neighbour_increment", .type = real, .default_value = "0.002", .min = 0, .max = 1,
       .doc = "h₁: increase of every bond sharing an element with the reformed one (neighbour "
              "and next_nearest schemes)."},
      {.key = "hardening.alpha", .type = real, .default_value = "5", .min = 0,
       .min_exclusive = true,
       .doc = "α of the exponential scheme h = h₀·exp(−α·d/d̄); smaller α hardens more bonds."},
      {.key = "hardening.h0", .type = real, .default_value = "0.016", .min = 0, .max = 1,
       .doc = "h₀ of the exponential scheme: the increase at zero distance."},
      {.key = "hardening.cutoff", .type = real, .default_value = "1e-5", .min = 0,
       .doc = "The exponential scheme skips increases h below this, which bounds its reach."},
      {.key = "hardening.saturation_strength", .type = real, .unit = "Pa", .default_value = "0", .min = 0,
       .max = 1e13,
       .doc = "τ_sat of a Voce-like saturation, every scheme: each increase becomes "
              "τ_c ← τ_c(1 + h(1 − τ_c/τ_sat)), so shear strengths approach τ_sat and the flow stress "
              "levels off; 0 means none (the paper's law, docs/model.md §5)."},

      {.key = "manybody.type", .type = choice, .default_value = "none",
       .choices = {"none", "volumetric", "local_strain"},
       .doc = "Many-body correction on each element's best-fit local strain: none, the volumetric "
              "term ½K_vΩθ² (docs/derivations.md §2.2) or the full ΔC (§2.3)."},
      {.key = "manybody.K_v", .type = real, .unit = "Pa", .default_value = "0", .min = 0,
       .doc = "K_v of the volumetric term ΔC = K_v I⊗I (local_strain adds it to its cubic ΔC too); it "
              "adds K_v to C11 and C12 and nothing to C44."},
      {.key = "manybody.dC11", .type = real, .unit = "Pa", .default_value = "0",
       .doc = "ΔC11 of the cubic ΔC of local_strain, in the crystal frame (rotated into each grain); "
              "it adds to C11. For an FCC packing with k_n + k_s = a·C44: C11 − 2C44 "
              "(docs/derivations.md §2.3)."},
      {.key = "manybody.dC12", .type = real, .unit = "Pa", .default_value = "0",
       .doc = "ΔC12 of local_strain (crystal frame); it adds to C12. FCC packing: C12 − (k_n − k_s)/a."},
      {.key = "manybody.dC44", .type = real, .unit = "Pa", .default_value = "0",
       .doc = "ΔC44 of local_strain (crystal frame); it adds to C44. ΔC may be indefinite: the pair "
              "bonds must carry the modes the local strain cannot see (docs/derivations.md §2.3)."},

      {.key = "plasticity.model", .type = choice, .default_value = "bonds", .choices = {"bonds", "slip"},
       .doc = "What plastic flow is: bonds that break and re-form (the paper's model, MODEL.md §5), or "
              "crystal plasticity on the slip systems of each element's lattice, with bonds carried by "
              "the plastic deformation (docs/crystal_plasticity.md). With slip, bonds.break_in_shear "
              "is false unless set: slip is plasticity, not damage."},
      {.key = "plasticity.lattice", .type = choice, .default_value = "fcc", .choices = {"fcc", "bcc"},
       .doc = "Slip systems: fcc {111}<110> or bcc {110}<111>, 12 each (docs/crystal_plasticity.md)."},
      {.key = "plasticity.crss", .type = real, .unit = "Pa", .default_value = "1.6e6", .min = 0,
       .min_exclusive = true,
       .doc = "ξ₀: initial slip resistance of every system (DAMASK's Cu: 1.6 MPa)."},
      {.key = "plasticity.saturation_crss", .type = real, .unit = "Pa", .default_value = "96.4e6", .min = 0,
       .min_exclusive = true,
       .doc = "ξ∞: the slip resistance hardening saturates at (DAMASK's Cu: 96.4 MPa)."},
      {.key = "plasticity.hardening_modulus", .type = real, .unit = "Pa", .default_value = "350e6", .min = 0,
       .doc = "h₀ of ξ̇_α = h₀|1 − ξ_α/ξ∞|ᵃ sgn(1 − ξ_α/ξ∞) Σ_β h_αβ|γ̇_β|; 0: no hardening."},
      {.key = "plasticity.hardening_exponent", .type = real, .default_value = "0.6", .min = 0,
       .min_exclusive = true,
       .doc = "a of the hardening law (DAMASK's Cu: 0.6)."},
      {.key = "plasticity.rate_exponent", .type = real, .default_value = "20", .min = 1, .max = 200,
       .doc = "n of the flow rule γ̇ = γ̇₀|τ/ξ|ⁿ sgn τ; large n is nearly rate-independent (DAMASK's "
              "Cu: 20)."},
      {.key = "plasticity.reference_rate", .type = real, .unit = "1/s", .default_value = "0", .min = 0,
       .doc = "γ̇₀ of the flow rule; 0 means the grips' nominal strain rate (2 × loading.velocity over "
              "the initial grip gap), so that an explicit run, far faster than a laboratory test, "
              "flows at the stresses the law gives at its reference rate."},
      {.key = "plasticity.latent_ratio", .type = real, .default_value = "1.4", .min = 0,
       .doc = "q: h_αβ is 1 for α = β and for systems on the same plane, q otherwise."},
      {.key = "plasticity.smoothing_passes", .type = integer, .default_value = "4", .min = 0, .max = 16,
       .doc = "p: passes of the neighbourhood smoothing S (within each grain) that both the slip's "
              "driving stress (Sᵖσ) and the plastic deformation that carries the bonds (SᵖΔL_p) go "
              "through. One element's Love–Weber stress scatters by about 34 % under a uniform load, "
              "which lets a crystal flow below Schmid's law where several systems share the load; S is "
              "self-adjoint, so the work of slip stays the energy the bonds release "
              "(docs/crystal_plasticity.md)."},

      {.key = "dynamics.damping", .type = real, .default_value = "0.7", .min = 0, .max = 1,
       .max_exclusive = true,
       .doc = "α of the PFC local damping F_d = −α|F|sign(v), per component of forces and "
              "moments (docs/model.md §6)."},
      {.key = "dynamics.viscous_damping", .type = real, .unit = "1/s", .default_value = "0", .min = 0,
       .doc = "Viscous damping rate c: each element feels F = −c m v and M = −c I ω, on top of "
              "local damping; 0 switches it off."},
      {.key = "dynamics.safety_factor", .type = real, .default_value = "0.5", .min = 0, .max = 1,
       .min_exclusive = true,
       .doc = "Time step as a fraction of the critical step (docs/derivations.md §6)."},
      {.key = "dynamics.timestep", .type = real, .unit = "s", .default_value = "0", .min = 0,
       .doc = "Fixed time step; 0 means safety_factor × the critical step. A step above the "
              "critical one is refused unless allow_unstable_timestep is set."},
      {.key = "dynamics.allow_unstable_timestep", .type = boolean, .default_value = "false",
       .doc = "Accept a dynamics.timestep above the critical step (a warning is printed); the run "
              "will most likely blow up (exit 3)."},
      {.key = "dynamics.density_scaling", .type = boolean, .default_value = "false",
       .doc = "Scale each element's mass and inertia so its critical step equals target_timestep "
              "(quasi-static runs only, docs/derivations.md §6)."},
      {.key = "dynamics.target_timestep", .type = real, .unit = "s", .default_value = "0",
       .min = 0,
       .doc = "Time step that density scaling aims at; it must be set when density_scaling is on."},

      {.key = "loading.velocity", .type = real, .unit = "m/s", .default_value = "5.0", .min = 0,
       .max = 1e4,
       .doc = "Axial speed of each grip; the two grips move apart in opposite directions. At most "
              "10 km/s, above the wave speed of any metal (a faster grip is a shock, not a test)."},
      {.key = "loading.ramp_time", .type = real, .unit = "s", .default_value = "0", .min = 0,
       .doc = "The grips accelerate smoothly (half a cosine) to full speed over this time, so no shock "
              "wave starts the test; 0 means three wave transits of the specimen, L/sqrt(E/rho) with E "
              "the bond modulus."},
      {.key = "loading.max_strain", .type = real, .default_value = "0.1", .min = 0,
       .min_exclusive = true,
       .doc = "The test stops when the strain reaches this value."},
      {.key = "loading.fracture_drop", .type = real, .default_value = "0.3", .min = 0, .max = 1,
       .min_exclusive = true, .max_exclusive = true,
       .doc = "The test stops at fracture: when the stress falls below this fraction of its peak."},
      {.key = "loading.grip_hold_length", .type = real, .unit = "m", .default_value = "0",
       .min = 0,
       .doc = "Axial length of each end region whose elements move with the grip; 0 means half "
              "the grip length for a dog-bone and 2.5 maximum radii otherwise."},
      {.key = "loading.max_steps", .type = integer, .default_value = "0", .min = 0,
       .doc = "The run stops after this many time steps (like --max-steps); 0 means no limit."},
      {.key = "loading.unload_at", .type = real_list, .default_value = "[]", .min = 0, .min_exclusive = true,
       .doc = "Extensometer strains at which the grips turn back until the stress has fallen to "
              "loading.unload_to of its value there, then pull on at loading.velocity (unload-reload; "
              "summary.json unloading_moduli_Pa). Increasing, each below loading.max_strain; each turn "
              "is a half-cosine over loading.ramp_time's ramp. Empty: none."},
      {.key = "loading.unload_to", .type = real, .default_value = "0.1", .min = 0, .max = 1,
       .min_exclusive = true, .max_exclusive = true,
       .doc = "Fraction of the stress at an unloading strain (loading.unload_at) at which the grips "
              "turn forward again."},

      {.key = "output.record_every", .type = integer, .default_value = "100", .min = 1,
       .doc = "Time steps between rows of stress_strain.csv."},
      {.key = "output.vtk_every", .type = integer, .default_value = "2000", .min = 0,
       .doc = "Time steps between VTK frames; 0 writes only the first and the last."},
      {.key = "output.vtk", .type = boolean, .default_value = "true",
       .doc = "Write vtk/series.pvd and its .vtu frames."},
      {.key = "output.plot", .type = boolean, .default_value = "true",
       .doc = "Draw stress_strain.png at the end of the run."},
      {.key = "output.progress_every", .type = integer, .default_value = "500", .min = 1,
       .doc = "Time steps between progress lines on the terminal (--quiet silences them)."},
      {.key = "output.reference_curve", .type = string, .default_value = "",
       .doc = "Stress–strain CSV drawn with the result on stress_strain.png; empty: none."},

      {.key = "checks.quasi_static_limit", .type = real, .default_value = "0.05", .min = 0,
       .min_exclusive = true,
       .doc = "Warn (once, on stderr and in summary.json) when the unbalanced-force ratio of a record "
              "after the start-up ramp exceeds this: inertia then carries that fraction of the bond "
              "forces and the curve depends on the loading rate (docs/model.md §6)."},
      {.key = "checks.escape_margin", .type = real, .default_value = "0.5", .min = 0,
       .min_exclusive = true,
       .doc = "Warn when a free element is farther than this fraction of the specimen's largest "
              "initial extent outside its initial bounding box, or its position is not finite."},

      {.key = "checkpoint.every", .type = integer, .default_value = "0", .min = 0,
       .doc = "Time steps between restart files in checkpoint/; 0 writes one only at the end."},
      {.key = "checkpoint.keep", .type = integer, .default_value = "2", .min = 1, .max = 1000,
       .doc = "Number of most recent checkpoints kept."},

      {.key = "elastic.cell_elements", .type = integer, .default_value = "1200", .min = 8,
       .doc = "Elements in the periodic cell of `demcp elastic` and `demcp fit` (a random packing "
              "whose specimen.size is not set). A polycrystal's K and G need a few hundred elements "
              "per grain to relax as a continuum does."},
      {.key = "elastic.strain", .type = real, .default_value = "1e-5", .min = 0, .max = 1e-2,
       .min_exclusive = true,
       .doc = "Amplitude h of the ±h affine strains of the elastic probe (docs/derivations.md §4): a small "
              "strain, at most 1 %; `demcp elastic` warns when the response at ±h is not linear."},
      {.key = "elastic.relax_tolerance", .type = real, .default_value = "1e-8", .min = 0,
       .min_exclusive = true,
       .doc = "The elastic probe relaxes each strain component (static conjugate-gradient solve) until "
              "the unbalanced-force ratio is below this."},
      {.key = "elastic.max_iterations", .type = integer, .default_value = "20000", .min = 1, .max = 1e9,
       .doc = "Most conjugate-gradient iterations per strain component of the elastic probe."},
  };
  return table;
}

}  // namespace demcp
