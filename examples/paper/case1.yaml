# Paper Case 1 (Truszkowska et al. 2017, Fig. 6a): bonds much stronger in shear than in tension
# (τ_c/σ_c = 7.5), so they break in tension; broken pairs that open beyond δ_max stay broken and voids
# form. Expect mostly tensile breaks (summary.json bonds_broken_tension) and early fracture.
# Runtime: a few minutes on 2 cores (18 000 elements). No hardening.
base: ../default.yaml
name: case1
bonds:
  tensile_strength: 0.6e9
  shear_strength: 4.5e9
  reform_limit: 0.15
