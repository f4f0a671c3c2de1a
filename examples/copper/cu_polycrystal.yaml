# Copper with all three cubic constants: isotropic pair bonds plus the many-body local-strain term
# (docs/derivations.md §2.3), fitted to Cu (C11 168.4, C12 121.4, C44 75.4 GPa;
# data/cubic_elastic_constants.csv) on an 8 000-element single-crystal cell by
#   demcp fit --model manybody --material cu --set elastic.cell_elements=8000
# (achieved 168.38 / 121.36 / 75.45 GPa), here in 100 random grains.
#   demcp elastic examples/copper/cu_polycrystal.yaml   # K and G of the polycrystal, 27 000-element cell
#   demcp run examples/copper/cu_polycrystal.yaml       # the default dog-bone in this material
# The fit carries over to other cell sizes only approximately (README); the bond strengths are the
# default's, not calibrated to copper.
base: ../default.yaml
name: cu_polycrystal
material:
  density: 8960.0
grains:
  count: 100
bonds:
  modulus: 88708704260.45006
manybody:
  type: local_strain
  dC11: 198485813673.28217
  dC12: 195274948357.58447
  dC44: 66553343312.30002
elastic:
  cell_elements: 27000    # 270 elements per grain: fewer relax too little (80 per grain: G 1.2 % above HS+)
  relax_tolerance: 1.0e-3 # K and G within 3e-6 of a 1e-8 solve, in a third of the iterations (measured)
