# Paper Case 2: similar tensile and shear strengths (τ_c/σ_c = 1); breaks split between both modes.
base: ../default.yaml
name: case2
bonds:
  tensile_strength: 1.0e9
  shear_strength: 1.0e9
  reform_limit: 0.15
