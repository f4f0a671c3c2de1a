#!/usr/bin/env python3
"""scripts/calibrate_curve.py (through the demcp Python module) on a tiny cylinder: the reported best is the least objective of its
trials, the reported errors are those of the stress the best run reaches, the quasi-static check runs
at half the velocity, and bad input is refused."""
import json
import os
import subprocess
import sys
import tempfile

source = sys.argv[1]
script = os.path.join(source, "scripts", "calibrate_curve.py")
out = tempfile.mkdtemp(prefix="calibrate_")
base = os.path.join(out, "tiny.yaml")
with open(base, "w") as f:
    f.write(f"base: {source}/examples/paper/hardening_exponential_cylinder.yaml\n"
            "name: tiny\nspecimen:\n  gauge_diameter: 2.2e-3\n  gauge_length: 4.4e-3\n"
            "loading:\n  velocity: 20\n")
target = os.path.join(source, "data", "nimonic75_600C_estimate.csv")
common = [sys.executable, script, "--base", base, "--target", target, "--max-strain", "0.01"]
r = subprocess.run(common + ["--param", "bonds.shear_strength=0.1e9:0.6e9", "--trials", "3", "--out", out],
                   capture_output=True, text=True)
assert r.returncode == 0, r.stdout + r.stderr
res = json.load(open(os.path.join(out, "calibration.json")))
objectives = [t["objective"] for t in res["trials"]]
assert len(objectives) == 3, objectives
assert res["objective"] == min(objectives), (res["objective"], objectives)
best = res["best"]
assert 0.1e9 <= best["bonds.shear_strength"] <= 0.6e9, best
assert set(res["rel_error_at_strain"]) == {"0.01", "0.02", "0.05", "0.1"}, res["rel_error_at_strain"]
# Fitted only to 1 %: the runs stop there, so the larger strains are not reached.
assert res["rel_error_at_strain"]["0.05"] is None and res["rel_error_at_strain"]["0.1"] is None
# The quasi-static check ran the best parameters at half the base's 20 m/s.
check = res["rate_check"]
assert check["velocity"] == 20 and check["half_velocity"] == 10, check
assert isinstance(check["rel_difference_at_strain"]["0.01"], float), check
assert check["rel_difference_at_strain"]["0.05"] is None, check
assert os.path.exists(os.path.join(out, "calibration.png"))
bad = subprocess.run(common + ["--param", "bonds.shear_strength=5:1", "--out", out], capture_output=True, text=True)
assert bad.returncode != 0 and "KEY=LO:HI" in bad.stderr, bad.stderr
print("ok")
