# demcp default simulation: what `demcp run` runs without a config file.
# A round dog-bone (ASTM E8 proportions, gauge diameter 5 mm, gauge length 20 mm) of about 18 000
# randomly packed elements, bonded with linear parallel bonds, pulled at both grips until it
# fractures or reaches 10 % strain. Bonds that break re-form while the pair stays within
# bonds.reform_limit of its original geometry (the paper's plasticity), and fail for good beyond it.
# Every key not written here takes its default: see docs/config.md (or results/<name>/config.yaml).
name: default
seed: 1
packing:
  type: random
  radius_min: 1.5e-4
  radius_max: 2.5e-4
specimen:
  shape: dogbone
  gauge_diameter: 5.0e-3
bonds:
  modulus: 200.0e9
  tensile_strength: 1.5e9
  shear_strength: 1.5e9
  reform_limit: 0.1
loading:
  velocity: 5.0
  max_strain: 0.1
