# An aluminium polycrystal of 100 random grains with crystal plasticity on the 12 {111}<110> slip
# systems of each element's lattice (docs/crystal_plasticity.md), DAMASK's classic Al phenopowerlaw
# example: n 20, a 2.25, h0 75 MPa, xi0 31 MPa, xi_inf 63 MPa, latent q 1.4; reference rate: the grips'
# nominal strain rate. The pair bonds are isotropic and not fitted to aluminium's constants: bond
# modulus 124 GPa gives aluminium's Young's modulus in the bulk of this packing (demcp elastic:
# K 33.0, G 30.4 GPa, E 69.7 GPa; Poisson's ratio 0.15, where pair bonds cannot reach aluminium's 0.35).
#   demcp run examples/crystal/al_polycrystal.yaml
base: ../default.yaml
name: al_polycrystal
material:
  density: 2700.0
specimen:
  shape: cylinder
  gauge_diameter: 5.0e-3
grains:
  count: 100
bonds:
  modulus: 124.0e9
plasticity:
  model: slip
  lattice: fcc
  crss: 31.0e6
  saturation_crss: 63.0e6
  hardening_modulus: 75.0e6
  hardening_exponent: 2.25
  rate_exponent: 20
  reference_rate: 0
  latent_ratio: 1.4
loading:
  velocity: 2.0
  max_strain: 0.05
