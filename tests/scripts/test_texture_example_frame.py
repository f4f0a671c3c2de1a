#!/usr/bin/env python3
"""scripts/texture_example_frame.py writes frames that `demcp texture` reads: a sharp <111> fibre
along z is all <111> (and its tensile axis is within 15 deg of no <100> or <110>: the nearest are
54.7 and 35.3 deg away), a sharp <100> fibre all <100>; all elements lie within 10 mm of the
middle, so the default gauge holds about half of them; a bad --fibre is refused."""
import json
import os
import subprocess
import sys
import tempfile

demcp, source = sys.argv[1], sys.argv[2]
script = os.path.join(source, "scripts", "texture_example_frame.py")
out = tempfile.mkdtemp(prefix="texture_example_")
# The figure is not needed here: a plotting interpreter that fails leaves the JSON alone.
env = dict(os.environ, DEMCP_PYTHON="/bin/false")
for fibre, fractions in (("111", {"100": 0.0, "110": 0.0, "111": 1.0}), ("100", {"100": 1.0, "110": 0.0, "111": 0.0})):
    frame = os.path.join(out, f"f{fibre}.vtu")
    r = subprocess.run([sys.executable, script, frame, "--elements", "2000", "--fibre", f"{fibre}:1", "--spread", "0"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([demcp, "texture", frame, "--quiet"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    t = json.load(open(os.path.join(out, f"f{fibre}_texture.json")))
    assert t["fibre_fractions"] == fractions, t["fibre_fractions"]
    # Uniform along 20 mm: the middle half holds a binomial half of 2000 (sigma 22).
    assert abs(t["elements"] - 1000) < 3 * 22.4, t["elements"]
bad = subprocess.run([sys.executable, script, os.path.join(out, "x.vtu"), "--fibre", "11:0.5"], capture_output=True,
                     text=True)
assert bad.returncode == 2 and "UVW:FRACTION" in bad.stderr, bad.stderr
print("ok")
