# The paper's small cylindrical assembly (Fig. 4b) for the hardening schemes: D = 11 mean element
# diameters, H = 2D, about 2 600 elements, so a run takes seconds instead of minutes. Shear-only failure
# with the exponential scheme as hardening_exponential.yaml; --set hardening.scheme=self or neighbour
# gives the other two. The paper found its average curve close to the large specimen's; what demcp
# measures is in the README ("Hardening on the small cylinder").
base: hardening_exponential.yaml
name: hardening_exponential_cylinder
specimen:
  shape: cylinder
  gauge_diameter: 4.4e-3
  gauge_length: 8.8e-3
