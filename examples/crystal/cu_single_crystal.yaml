# A copper single crystal pulled along [001] with crystal plasticity on its 12 {111}<110> slip systems
# (docs/crystal_plasticity.md). Elasticity: the many-body fit of Cu of examples/copper/cu_polycrystal.yaml
# (C11 168.4, C12 121.4, C44 75.4 GPa). Flow and hardening: DAMASK's phenopowerlaw parameters for Cu
# (Takeuchi 1975 fit): n 20, a 0.6, h0 350 MPa, xi0 1.6 MPa, xi_inf 96.4 MPa; DAMASK's reference rate
# 3e-3 1/s is replaced by the grips' nominal strain rate (reference_rate 0), since an explicit run is
# far faster than the laboratory test the fit describes. DAMASK's seven-entry latent hardening matrix
# is reduced to self/coplanar 1 and latent q = 1.4.
#   demcp run examples/crystal/cu_single_crystal.yaml
base: ../default.yaml
name: cu_single_crystal
material:
  density: 8960.0
specimen:
  shape: cylinder
  gauge_diameter: 4.6e-3    # about 5 300 elements
grains:
  count: 1
  orientation: fixed
  euler_deg: [0, 0, 0]      # tensile axis z along the crystal's [001]
bonds:
  modulus: 88708704260.45006
manybody:
  type: local_strain
  dC11: 198485813673.28217
  dC12: 195274948357.58447
  dC44: 66553343312.30002
plasticity:
  model: slip
  lattice: fcc
  crss: 1.6e6
  saturation_crss: 96.4e6
  hardening_modulus: 350.0e6
  hardening_exponent: 0.6
  rate_exponent: 20
  reference_rate: 0
  latent_ratio: 1.4
loading:
  velocity: 2.0
  max_strain: 0.05
