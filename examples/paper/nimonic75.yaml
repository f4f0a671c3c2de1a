# Nimonic 75 at 600 °C, calibrated: the paper's small cylinder (hardening_exponential_cylinder.yaml:
# shear-only failure, exponential hardening) with rewiring on, and the bond modulus, shear strength,
# hardening increment h0 and reform limit fitted by scripts/calibrate_curve.py to
# ../../data/nimonic75_600C_estimate.csv, which is an ESTIMATE of the 600 °C curve, not measured data.
# The fit, its error at 1/2/5/10 % strain and how far this specimen stretches are in the README
# ("Calibrating to a curve"). Weak bonds that break and re-form all the time carry the flow here, so
# the run is far from quasi-static (unbalanced-force ratio about 1): the curve depends on the rate.
base: hardening_exponential_cylinder.yaml
name: nimonic75
bonds:
  modulus: 1.68489e11
  shear_strength: 1.38807e7
  reform_limit: 1.81027
  rewiring: true
hardening:
  h0: 0.021434
loading:
  max_strain: 0.45
