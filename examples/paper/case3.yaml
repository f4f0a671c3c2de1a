# Paper Case 3: bonds much weaker in shear (τ_c/σ_c = 0.15), so they break in shear; shear bands
# (shear_strain in the VTU frames) and the largest plastic strain before fracture.
base: ../default.yaml
name: case3
bonds:
  tensile_strength: 3.0e9
  shear_strength: 0.45e9
  reform_limit: 0.15
