# Nimonic 75 at 600 °C, calibrated: the paper's small cylinder (hardening_exponential_cylinder.yaml:
# shear-only failure, exponential hardening with α = 5) with rewiring on, pulled slowly enough that
# halving the rate changes the curve by less than 1 %, and fitted by hand, one parameter per feature
# of ../../data/nimonic75_600C_estimate.csv, which is an ESTIMATE of the 600 °C curve, not measured
# data (README, "Calibrating to a curve", has the numbers):
#   bonds.modulus        the elastic slope, E ≈ 184 GPa (the assembly gives E ≈ 0.48 × the bond modulus)
#   bonds.shear_strength the 0.2 % offset yield, 240 MPa (the first bonds to slip)
#   hardening.h0         the rise of the flow stress from 265 MPa at 1 % to 420 MPa at 10 %
#   hardening.saturation_strength  the ultimate stress, about 600 MPa: shear strengths level off at τ_sat
#   bonds.reform_limit   the elongation, about 40 %: slip beyond δ_max is damage, and the specimen necks
base: hardening_exponential_cylinder.yaml
name: nimonic75
bonds:
  modulus: 400e9
  shear_strength: 140e6
  reform_limit: 0.95
  rewiring: true
hardening:
  h0: 0.012
  saturation_strength: 270e6
loading:
  velocity: 0.0625
  max_strain: 0.5
