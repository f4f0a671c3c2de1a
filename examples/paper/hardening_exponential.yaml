# Paper hardening scheme (exponential), shear-only failure (the paper's "simulated slip"): each time a bond
# breaks in shear and re-forms, its shear strength (and, by scheme, its neighbours') rises by the
# configured increment: self 1.6 %; neighbour 1.6 % + 0.2 % on bonds sharing an element;
# exponential h0 exp(-α d/d̄) with h0 = 1.6 %. Compare with ../../data/nimonic75_600C_estimate.csv
# (an ESTIMATE of the 600 °C curve, not measured data).
base: ../default.yaml
name: hardening_exponential
bonds:
  break_in_tension: false
  shear_strength: 0.6e9
  reform_limit: 0.3
hardening:
  scheme: exponential
  alpha: 5
output:
  reference_curve: ../../data/nimonic75_600C_estimate.csv
