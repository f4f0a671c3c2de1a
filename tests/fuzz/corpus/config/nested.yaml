name: tensile_small
seed: 42
packing:
  type: random
  porosity: 0.36
  lattice_cells: [4, 4, 4]
specimen:
  size: [4e-3, 4e-3, 8e-3]
bonds:
  modulus: 1.2e11
  tensile_strength: 1.5e9
  reform: true
loading:
  velocity: 0.05
  max_strain: 0.2
checkpoint:
  every: 1000
  keep: 3
