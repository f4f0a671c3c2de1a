# The time-to-solution problem of docs/performance.md: the paper's exponential hardening (scheme iii,
# shear-only failure) on a dog-bone of about 50 000 elements (the default's shape with the gauge
# diameter scaled from 5 to 7 mm), with rewiring so that it can stretch to 10 % strain.
# bench/time_to_solution.sh runs it at this rate and at half of it and compares the two curves.
base: ../paper/hardening_exponential.yaml
name: dogbone_50k_exponential
specimen:
  gauge_diameter: 7.0e-3
bonds:
  rewiring: true
loading:
  max_strain: 0.1
output:
  vtk: false
  plot: false
