# SPDX-License-Identifier: MIT
"""examples/python/: the parameter study and the callback loading program run, shortened."""
import csv
import json
import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLES = os.path.join(SOURCE, "examples", "python")


def run(script, *args):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], capture_output=True, text=True,
                       env=os.environ)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_strength_sweep_yield_rises_with_the_bond_strength(tmp_path):
    run("strength_sweep.py", "--strengths", "250e6,400e6", "--max-strain", "0.012", "--out", str(tmp_path))
    points = json.loads((tmp_path / "sweep.json").read_text())
    yields = [p["yield_stress_0p2_Pa"] for p in points]
    assert None not in yields and yields[1] > yields[0], points
    assert (tmp_path / "sweep.png").exists()


def test_load_hold_unload_program_unloads_and_pulls_on(tmp_path):
    out = run("custom_loading.py", "--hold-at", "0.006", "--hold-steps", "500", "--every", "20",
              "--set", "loading.velocity=4", "--out", str(tmp_path / "run"))
    assert "'reload'" in out, out
    rows = list(csv.DictReader(open(tmp_path / "run" / "stress_strain.csv")))
    stress = [float(r["stress_Pa"]) for r in rows]
    grip = [float(r["grip_strain"]) for r in rows]
    peak = max(stress[: stress.index(max(stress)) + 1])
    # The grips went back (grip strain fell), the stress with them to almost nothing, then both rose again.
    lowest = min(range(len(grip)), key=lambda k: grip[k] if k > grip.index(max(grip[: len(grip) // 2])) else 1e9)
    assert stress[lowest] < 0.1 * peak
    assert grip[-1] > grip[lowest] and stress[-1] > 0.5 * peak
    assert (tmp_path / "run" / "summary.json").exists() and (tmp_path / "run" / "load_hold_unload.png").exists()
